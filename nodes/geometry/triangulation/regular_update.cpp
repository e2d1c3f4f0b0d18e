// Warm-started regular triangulation (see triangulation.hpp, regular_triangulation_update):
// Lawson flips (the paper's Sec. 3.2 Step 1) from the previous connectivity after a small
// change of the weights and/or the interior positions, on a face-adjacency structure, with a
// full rebuild whenever the result could differ from regular_triangulation(ps, w).
#include <algorithm>

#include "geometry/input/weights.hpp"
#include "geometry/triangulation/predicates.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {
namespace {

// Faces with their neighbours: nb[f][k] = face across edge (f[k], f[k+1]), -1 on the boundary.
class FlipFaces {
 public:
  FlipFaces(const VertexData<Point2>& p, const VertexData<double>& w, std::vector<Face> faces)
      : p_(p), w_(w), f_(std::move(faces)), nb_(f_.size(), {-1, -1, -1}) {
    // half-edges u->v grouped by u (CSR); the twin of u->v is found among v's
    const int nv = static_cast<int>(p.size());
    std::vector<int> start(nv + 1, 0);
    for (const Face& F : f_)
      for (int v : F)
        ++start[v + 1];
    for (int i = 0; i < nv; ++i)
      start[i + 1] += start[i];
    struct Half {
      int to, face, k;
    };
    std::vector<Half> half(3 * f_.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < static_cast<int>(f_.size()); ++f)
      for (int k = 0; k < 3; ++k)
        half[fill[f_[f][k]]++] = {f_[f][(k + 1) % 3], f, k};
    // each pair once, from its smaller end (the twin's side set at the same time)
    for (int u = 0; u < nv; ++u)
      for (int h = start[u]; h < start[u + 1]; ++h) {
        const int v = half[h].to;
        if (v < u) continue;
        for (int g = start[v]; g < start[v + 1]; ++g)
          if (half[g].to == u) {
            nb_[half[h].face][half[h].k] = half[g].face;
            nb_[half[g].face][half[g].k] = half[h].face;
          }
      }
  }

  /// Every face strictly CCW with the current points.
  bool all_ccw() const {
    for (const Face& F : f_)
      if (orientation(p_[F[0]], p_[F[1]], p_[F[2]]) <= 0) return false;
    return true;
  }

  /// Flips every non-regular edge with a strictly convex quadrilateral until none is left (or
  /// more than max_flips). Sets `flips`; returns the worst edge after them: +1 some interior
  /// edge is still non-regular (its quadrilateral is concave), 0 some edge is degenerate
  /// (cocircular in the power sense: the regular triangulation is not unique), -1 all are
  /// strictly regular. Without a flip, one pass over the edges.
  int flip_all(int max_flips, int& flips) {
    std::vector<std::pair<int, int>> stack;
    flips = 0;
    if (scan(&stack) < 0) return -1;
    while (!stack.empty() && flips <= max_flips) {
      const auto [f, k] = stack.back();
      stack.pop_back();
      if (nb_[f][k] < 0 || side(f, k) <= 0) continue;
      if (flip(f, k, stack)) ++flips;
    }
    return scan(nullptr);
  }

  std::vector<Face>& faces() { return f_; }

 private:
  // the worst side() over the interior edges; the non-regular ones pushed onto `bad`
  int scan(std::vector<std::pair<int, int>>* bad) const {
    int worst = -1;
    for (int f = 0; f < static_cast<int>(f_.size()); ++f)
      for (int k = 0; k < 3; ++k)
        if (nb_[f][k] > f) {
          const int s = side(f, k);
          worst = std::max(worst, s);
          if (s > 0 && bad) bad->push_back({f, k});
        }
    return worst;
  }
  int index_of(int g, int v) const { return f_[g][0] == v ? 0 : f_[g][1] == v ? 1 : 2; }
  // power_side of the edge (f[k], f[k+1]) with its opposite vertex d in the neighbour face
  int side(int f, int k) const {
    const int a = f_[f][k], b = f_[f][(k + 1) % 3], c = f_[f][(k + 2) % 3];
    const int g = nb_[f][k];
    const int d = f_[g][(index_of(g, a) + 1) % 3];
    return power_side(p_[a], w_[a], p_[b], w_[b], p_[c], w_[c], p_[d], w_[d]);
  }
  void repoint(int g, int from, int to) {
    if (g < 0) return;
    for (int m = 0; m < 3; ++m)
      if (nb_[g][m] == from) nb_[g][m] = to;
  }
  // f = (a, b, c), g = (b, a, d) -> f = (a, d, c), g = (d, b, c) when the quad is convex
  bool flip(int f, int k, std::vector<std::pair<int, int>>& stack) {
    const int a = f_[f][k], b = f_[f][(k + 1) % 3], c = f_[f][(k + 2) % 3];
    const int g = nb_[f][k];
    const int j = index_of(g, b);  // g = (b, a, d) from j
    const int d = f_[g][(j + 2) % 3];
    if (orientation(p_[a], p_[d], p_[c]) <= 0 || orientation(p_[d], p_[b], p_[c]) <= 0)
      return false;  // concave: Step 2 would hide a vertex; left to the final check
    const int n_bc = nb_[f][(k + 1) % 3], n_ca = nb_[f][(k + 2) % 3];
    const int n_ad = nb_[g][(j + 1) % 3], n_db = nb_[g][(j + 2) % 3];
    f_[f] = {a, d, c};
    nb_[f] = {n_ad, g, n_ca};
    f_[g] = {d, b, c};
    nb_[g] = {n_db, n_bc, f};
    repoint(n_ad, g, f);
    repoint(n_bc, f, g);
    // the four outer edges may have become non-regular
    stack.push_back({f, 0});
    stack.push_back({f, 2});
    stack.push_back({g, 0});
    stack.push_back({g, 1});
    return true;
  }

  const VertexData<Point2>& p_;
  const VertexData<double>& w_;
  std::vector<Face> f_;
  std::vector<std::array<int, 3>> nb_;
};

bool same_boundary(const Triangulation& prev, const PointSet& ps, const VertexData<double>& w) {
  if (ps.loops != prev.loops) return false;
  for (const auto& L : ps.loops)
    for (int v : L)
      if (ps.points[v] != prev.points[v] || w[v] != prev.weights[v]) return false;
  return true;
}

}  // namespace

Triangulation regular_triangulation_update(const Triangulation& prev, const PointSet& ps,
                                           const VertexData<double>& w) {
  // A triangulation made from a given mesh (which may overlap itself in xy, Fig. 9) is not
  // the triangulation of its points' domain: it is updated by the augmented flip algorithm
  // from its own connectivity, never rebuilt from the points.
  if (prev.method == TriangulationMethod::given_mesh_flips) {
    PointSet mesh_ps = ps;
    mesh_ps.loops = prev.loops;
    return regular_triangulation(mesh_ps, w, prev.faces);
  }
  const TriangulationMethod method = ps.convex ? TriangulationMethod::cgal_regular
                                               : TriangulationMethod::constrained_delaunay_flips;
  const bool warm = prev.method == method && prev.hidden.empty() && prev.nonregular.empty() &&
                    prev.points.size() == ps.points.size() && w.size() == ps.points.size() &&
                    !prev.faces.empty() && same_boundary(prev, ps, w);
  if (!warm) return regular_triangulation(ps, w);
  // the point checks without the duplicate search: an all-CCW triangulation of the same
  // boundary is an embedding, so two points at one position would fail all_ccw()
  validate_point_set(ps, /*check_duplicates=*/false);
  validate_weights(w, ps.points.size());
  FlipFaces mesh(ps.points, w, prev.faces);
  if (!mesh.all_ccw()) return regular_triangulation(ps, w);
  const int max_flips = 20 * static_cast<int>(prev.faces.size()) + 1000;
  int flips = 0;
  if (mesh.flip_all(max_flips, flips) >= 0 || flips > max_flips)
    return regular_triangulation(ps, w);
  Triangulation t;
  t.points = ps.points;
  t.weights = w;
  t.supported = ps.supported;
  t.support_z = ps.support_z;
  t.faces = canonical_faces(std::move(mesh.faces()));
  t.loops = prev.loops;
  t.flips = flips;
  t.method = method;
  return t;
}

}  // namespace vaultgraph::geometry
