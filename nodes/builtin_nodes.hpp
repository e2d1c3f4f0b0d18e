// Internal: one factory per built-in node type, each defined in its own file in nodes/.
// builtin_nodes.cpp registers them all.
#pragma once

#include <functional>

#include "vaultgraph/engine/node_type.hpp"

namespace vaultgraph::nodes {

/// A param descriptor in one line; set min / max / choices / check on the result.
inline ParamSpec makeParam(std::string name, ParamKind kind, nlohmann::json defaultValue,
                           std::string doc) {
  ParamSpec p;
  p.name = std::move(name);
  p.kind = kind;
  p.defaultValue = std::move(defaultValue);
  p.doc = std::move(doc);
  return p;
}

/// A metric read from output `port`, whose value type is V.
template <class V>
MetricSpec makeMetric(std::string name, std::string port, std::string doc,
                      std::function<double(const V&)> f) {
  return MetricSpec{std::move(name), std::move(port), std::move(doc),
                    [f = std::move(f)](const Value& v) { return f(dynamic_cast<const V&>(v)); }};
}

NodeType numberNode();              // number_node.cpp
NodeType mathNode();                // math_node.cpp
NodeType pointSetNode();            // point_set_node.cpp
NodeType weightsNode();             // weights_node.cpp
NodeType regularTriangulateNode();  // regular_triangulate_node.cpp
NodeType powerDualNode();           // power_dual_node.cpp
NodeType forceDensityNode();        // force_density_node.cpp
NodeType heightSolveNode();         // height_solve_node.cpp
NodeType cimcSmoothNode();             // cimc_smooth_node.cpp
NodeType odtRemeshNode();              // odt_remesh_node.cpp
NodeType qpEditNode();                 // qp_edit_node.cpp
NodeType fitWeightsNode();             // fit_weights_node.cpp
NodeType weightsFromReciprocalNode();  // weights_from_reciprocal_node.cpp
NodeType importNetworkNode();       // import_network_node.cpp

}  // namespace vaultgraph::nodes
