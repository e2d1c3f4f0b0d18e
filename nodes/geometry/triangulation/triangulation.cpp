// Dispatch between the CGAL path and the flip path (see triangulation.hpp).
#include "geometry/triangulation/triangulation.hpp"

#include <algorithm>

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
