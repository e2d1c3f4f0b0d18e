// Dispatch between the CGAL path and the flip path (see triangulation.hpp).
#include "geometry/triangulation/triangulation.hpp"

#include <algorithm>
#include <cmath>

#include "geometry/input/polygon.hpp"
#include "geometry/input/weights.hpp"
#include "geometry/triangulation/mesh_topology.hpp"

namespace vaultgraph::geometry {
namespace {

Triangulation start(const PointSet& ps, const VertexData<double>& w, bool check_duplicates = true) {
  validate_point_set(ps, check_duplicates);
  validate_weights(w, ps.points.size());
  Triangulation t;
  t.points = ps.points;
  t.weights = w;
  t.supported = ps.supported;
  t.support_z = ps.support_z;
  return t;
}

std::vector<Edge> loop_edges(const PointSet& ps) {
  std::vector<Edge> e;
  for (const auto& L : ps.loops)
    for (std::size_t k = 0; k < L.size(); ++k) {
      const int a = L[k], b = L[(k + 1) % L.size()];
      e.push_back({std::min(a, b), std::max(a, b)});
    }
  return e;
}

// loops: the boundary of the final mesh (computed from the faces unless given), outer loop
// (largest CCW area) first
void finish(Triangulation& t, const PointSet& ps, std::vector<std::vector<int>> loops = {}) {
  if (t.faces.empty()) throw GeometryError("triangulation has no faces (every vertex hidden)");
  std::vector<char> hidden(t.points.size(), 0);
  for (int v : t.hidden)
    hidden[v] = 1;
  if (loops.empty()) loops = boundary_loops(static_cast<int>(t.points.size()), t.faces);
  std::vector<double> area;
  for (const auto& L : loops) {
    std::vector<Point2> q;
    for (int v : L)
      q.push_back(t.points[v]);
    area.push_back(signed_area(q));
  }
  std::vector<int> order(loops.size());
  for (std::size_t k = 0; k < order.size(); ++k)
    order[k] = static_cast<int>(k);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) { return area[a] > area[b]; });
  for (int k : order) {
    auto L = loops[k];
    // start each loop at its smallest index: deterministic
    std::rotate(L.begin(), std::min_element(L.begin(), L.end()), L.end());
    t.loops.push_back(std::move(L));
  }
  // every interior vertex hidden?
  const auto boundary = ps.boundary_flags();
  int interior = 0, interior_hidden = 0;
  for (std::size_t i = 0; i < t.points.size(); ++i)
    if (!boundary[i]) ++interior, interior_hidden += hidden[i];
  if (interior > 0 && interior_hidden == interior)
    throw GeometryError("every interior vertex is hidden (" + std::to_string(interior) +
                        " of them, e.g. vertex " + std::to_string(t.hidden.front()) +
                        "): the weights leave no free vertex");
}

// Points that a point set puts on a straight edge of a convex domain (boundary spacing,
// a circle's polygon) are collinear with the edge's ends only up to round-off: a point a few
// ulps outside the chord is a hull vertex of CGAL's triangulation and leaves a face of three
// boundary points with zero area in double precision (PowerDual cannot dualise it). With the
// points exactly on the chord that face does not exist, so it is removed: a face whose three
// vertices are on the outer loop and whose doubled area is at most 1e-9 |longest edge|^2
// (round-off is ~1e-16 of it; a genuine thin corner of a domain is far above). A face is kept
// when removing it would leave one of its vertices in no face. Returns true when some face
// was removed (the boundary is then no longer CGAL's hull).
bool drop_boundary_slivers(Triangulation& t, const PointSet& ps) {
  if (ps.loops.empty()) return false;
  std::vector<char> on_outer(t.points.size(), 0);
  for (int v : ps.loops[0])
    on_outer[v] = 1;
  std::vector<int> faces_at(t.points.size(), 0);
  for (const Face& f : t.faces)
    for (int v : f)
      ++faces_at[v];
  std::vector<char> drop(t.faces.size(), 0);
  bool any = false;
  for (std::size_t k = 0; k < t.faces.size(); ++k) {
    const Face& f = t.faces[k];
    if (!on_outer[f[0]] || !on_outer[f[1]] || !on_outer[f[2]]) continue;
    const Point2 &a = t.points[f[0]], &b = t.points[f[1]], &c = t.points[f[2]];
    const double cross = (b - a).x() * (c - a).y() - (b - a).y() * (c - a).x();
    const double longest =
        std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
    if (std::abs(cross) > 1e-9 * longest) continue;
    if (faces_at[f[0]] < 2 || faces_at[f[1]] < 2 || faces_at[f[2]] < 2) continue;
    for (int v : f)
      --faces_at[v];
    drop[k] = 1;
    any = true;
  }
  if (!any) return false;
  std::size_t kept = 0;
  for (std::size_t k = 0; k < t.faces.size(); ++k)
    if (!drop[k]) t.faces[kept++] = t.faces[k];
  t.faces.resize(kept);  // still sorted: removal keeps the order
  return true;
}

}  // namespace

Triangulation regular_triangulation(const PointSet& ps, const VertexData<double>& w) {
  // convex: CGAL keeps one vertex of two points at the same position and hides the other, so
  // duplicates are searched among the hidden points only (none, usually), after CGAL
  Triangulation t = start(ps, w, /*check_duplicates=*/!ps.convex);
  if (ps.convex) {
    RegularFaces rf = cgal_regular_faces(ps.points, w);
    check_duplicates_among(ps.points, rf.hidden);
    t.faces = std::move(rf.faces);
    t.hidden = std::move(rf.hidden);
    t.method = TriangulationMethod::cgal_regular;
    if (drop_boundary_slivers(t, ps))
      finish(t, ps);  // the boundary from the faces
    else
      finish(t, ps, {std::move(rf.hull)});  // the hull from CGAL: no boundary scan of the faces
    return t;
  } else {
    FlipResult r = regular_flips(ps.points, w, constrained_delaunay_faces(ps), loop_edges(ps));
    t.faces = std::move(r.faces);
    t.hidden = std::move(r.hidden);
    t.flips = r.flips;
    t.nonregular = std::move(r.nonregular);
    t.method = TriangulationMethod::constrained_delaunay_flips;
  }
  finish(t, ps);
  return t;
}

Triangulation regular_triangulation(const PointSet& ps, const VertexData<double>& w,
                                    const std::vector<Face>& initial_faces) {
  Triangulation t = start(ps, w);
  for (std::size_t f = 0; f < initial_faces.size(); ++f)
    for (int v : initial_faces[f])
      if (v < 0 || v >= ps.size())
        throw GeometryError("initial face " + std::to_string(f) + " names vertex " +
                            std::to_string(v) + ", out of range");
  FlipResult r = regular_flips(ps.points, w, initial_faces, loop_edges(ps));
  t.faces = std::move(r.faces);
  t.hidden = std::move(r.hidden);
  t.flips = r.flips;
  t.nonregular = std::move(r.nonregular);
  t.method = TriangulationMethod::given_mesh_flips;
  finish(t, ps);
  return t;
}

}  // namespace vaultgraph::geometry
