// PowerDual: the power diagram of a regular triangulation — weighted circumcenters, dual
// edges, power cells and their signed areas, and the segment tuples of unsupported boundary
// segments (paper Sec. 3.2, 3.4; docs/conventions.md).
#include "builtin_nodes.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "values.hpp"

namespace vaultgraph::nodes {

namespace g = geometry;

NodeType powerDualNode() {
  NodeType t;
  t.name = "PowerDual";
  t.version = 1;
  t.summary = "Power diagram of a triangulation: circumcenters, cells, areas, segment tuples.";
  t.doc =
      "Weighted circumcenters c_f (equal power distance to the face's vertices), dual edges, "
      "power-cell polygons in ring order (never sorted by angle: a cell need not contain its "
      "site) and their signed areas A_i. For every unsupported boundary segment (and hole) the "
      "tuple (a_k, b_k, h_k): the common dual vertex of the segment's cells and the plane "
      "z = a_k x + b_k y + h_k of their lifted points (Sec. 3.4). An unsupported convex "
      "boundary vertex is an error naming it, and so is a segment whose cells do not close "
      "(within `segment_tolerance` times the diameter).";
  t.inputs = {{"triangulation", "Triangulation", true, "a regular triangulation"}};
  t.outputs = {{"diagram", "PowerDiagram", true, "the power dual (holds its triangulation)"}};
  ParamSpec tol = makeParam("segment_tolerance", ParamKind::Number, 1e-8,
                            "how far a segment's bisectors may miss their common point, relative "
                            "to the diameter");
  tol.min = 0;
  t.params = {tol};
  t.metrics = {makeMetric<PowerDiagramValue>(
      "segments", "diagram", "number of unsupported segments (segment tuples)",
      [](const PowerDiagramValue& v) { return v.diagram.segments.size(); })};
  t.compute = [](ComputeContext& ctx) {
    const auto& tri = ctx.input<TriangulationValue>("triangulation");
    g::PowerDualOptions options;
    options.segment_tolerance = ctx.number("segment_tolerance");
    auto value = std::make_shared<PowerDiagramValue>();
    value->diagram = g::power_dual(tri.triangulation, options);
    ctx.setOutput("diagram", value);
  };
  return t;
}

}  // namespace vaultgraph::nodes
