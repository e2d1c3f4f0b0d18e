// RegularTriangulate: the regular (weighted Delaunay) triangulation of the weighted points
// (paper Sec. 3.2): CGAL's Regular_triangulation_2 on convex domains, the augmented edge-flip
// algorithm from a constrained Delaunay triangulation (concave domains, holes) or from a
// given initial mesh.
#include <stdexcept>

#include "builtin_nodes.hpp"
#include "geometry/triangulation/triangulation.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;

namespace {
void compute(ComputeContext& ctx) {
  const auto& points = ctx.input<PointSetValue>("points");
  const auto& weights = ctx.input<WeightsValue>("weights");
  if (weights.weights.size() != points.points.points.size())
    throw std::runtime_error("weights has " + std::to_string(weights.weights.size()) +
                             " values for " + std::to_string(points.points.points.size()) +
                             " points (were they made from another point set?)");
  const std::string method = ctx.string("method");
  auto value = std::make_shared<TriangulationValue>();
  const bool fromMesh =
      !points.initialFaces.empty() && method != "cgal" && method != "delaunay_flips";
  if (method == "mesh_flips" && points.initialFaces.empty())
    throw std::runtime_error(
        "method 'mesh_flips' needs a point set read from a mesh (layout 'mesh')");
  if (method == "cgal" && !points.points.convex)
    throw std::runtime_error("method 'cgal' needs a convex domain without holes; use 'auto'");
  if (fromMesh) {
    value->triangulation =
        g::regular_triangulation(points.points, weights.weights, points.initialFaces);
  } else if (method == "delaunay_flips" && points.points.convex) {
    g::PointSet ps = points.points;
    ps.convex = false;  // force the constrained Delaunay + flips path
    value->triangulation = g::regular_triangulation(ps, weights.weights);
  } else {
    value->triangulation = g::regular_triangulation(points.points, weights.weights);
  }
  ctx.setOutput("triangulation", value);
}
}  // namespace

NodeType regularTriangulateNode() {
  NodeType t;
  t.name = "RegularTriangulate";
  t.version = 1;
  t.summary = "Regular triangulation of weighted points (Sec. 3.2): faces, hidden vertices, flips.";
  t.doc =
      "`method` `auto` picks CGAL's `Regular_triangulation_2` (exact predicates) for a convex "
      "domain without holes, the augmented edge-flip algorithm from a constrained Delaunay "
      "triangulation for concave domains and holes, and the flip algorithm from the given "
      "faces for a point set read from a mesh (which may overlap itself in xy, Fig. 9). The "
      "flip algorithm flips non-regular edges whose quadrilateral is convex and hides the "
      "vertex at the concave corner of a non-regular edge otherwise; boundary and constraint "
      "edges are never flipped. `cgal`, `delaunay_flips` and `mesh_flips` force a path.\n\n"
      "Hidden vertices (whose weight is too small to own a power cell) are in no face; they "
      "are listed in `hidden`. An error when every interior vertex is hidden, or on NaN or "
      "infinite coordinates or weights.";
  t.inputs = {{"points", "PointSet", true, "the sites"},
              {"weights", "Weights", true, "one weight per site"}};
  t.outputs = {
      {"triangulation", "Triangulation", true, "faces, weights, hidden vertices, flip count"}};
  ParamSpec method = makeParam("method", ParamKind::Enum, "auto", "which construction");
  method.choices = {"auto", "cgal", "delaunay_flips", "mesh_flips"};
  t.params = {method};
  using T = TriangulationValue;
  t.metrics = {
      makeMetric<T>("hidden", "triangulation", "number of hidden vertices",
                    [](const T& v) { return v.triangulation.hidden.size(); }),
      makeMetric<T>("flips", "triangulation", "edge flips performed",
                    [](const T& v) { return v.triangulation.flips; }),
      makeMetric<T>("faces", "triangulation", "number of triangles",
                    [](const T& v) { return v.triangulation.faces.size(); }),
      makeMetric<T>("vertices", "triangulation", "number of sites (hidden included)",
                    [](const T& v) { return v.triangulation.points.size(); }),
  };
  t.compute = compute;
  return t;
}

}  // namespace vaultgraph::nodes
