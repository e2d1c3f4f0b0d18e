// Point: a constant point (x, y) of the plane, as JSON [x, y] for json params.
#include "../builtin_nodes.hpp"

namespace vaultgraph::nodes {

NodeType pointNode() {
  NodeType t;
  t.name = "Point";
  t.version = 1;
  t.summary = "A constant point (x, y) of the plane.";
  t.doc = "Outputs the Point [x, y]; it drives json params (as the array [x, y]).";
  t.outputs = {{"point", "Point", true, "the point [x, y]"}};
  t.params = {makeParam("x", ParamKind::Number, 0.0, "x coordinate"),
              makeParam("y", ParamKind::Number, 0.0, "y coordinate")};
  t.metrics = {
      makeMetric<PointValue>("x", "point", "x coordinate", [](const PointValue& p) { return p.x; }),
      makeMetric<PointValue>("y", "point", "y coordinate",
                             [](const PointValue& p) { return p.y; })};
  t.compute = [](ComputeContext& ctx) {
    ctx.setOutput("point", makeValue<PointValue>(ctx.number("x"), ctx.number("y")));
  };
  return t;
}

}  // namespace vaultgraph::nodes
