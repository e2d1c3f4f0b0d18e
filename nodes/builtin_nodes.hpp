// Internal: one factory per built-in node type, each defined in its own file in nodes/.
// builtin_nodes.cpp registers them all.
#pragma once

#include <algorithm>
#include <functional>
#include <type_traits>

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

/// ParamSpec::usedOnlyWith for a param read only when the Enum param `mode` is one of
/// `values`: its messages say "layout 'grid' or 'jittered_grid'". When the mode itself is
/// invalid (absent from the checked params) the param counts as read: one error, not two.
inline ParamSpec::Use usedWithMode(const std::string& mode,
                                   const std::vector<std::string>& values) {
  std::string modes = mode + " ";
  for (std::size_t i = 0; i < values.size(); ++i)
    modes += (i == 0 ? "'" : i + 1 == values.size() ? " or '" : ", '") + values[i] + "'";
  return {modes, [mode, values](const nlohmann::json& params) {
            auto it = params.find(mode);
            return it == params.end() || !it->is_string() ||
                   std::find(values.begin(), values.end(), it->get<std::string>()) != values.end();
          }};
}

/// The largest iteration count any node accepts (`iterations`, `max_iterations`): a loop
/// counter is an int, and no solver here needs more.
inline constexpr int kMaxIterations = 1000000;
/// The largest index or count param narrowed to an int (vertex / face indices, sizes).
inline constexpr int kMaxIndexParam = 2147483647;

/// A metric read from output `port`, whose value type is V. When `f` returns an integer type
/// the metric is a count (MetricSpec::integer).
template <class V, class F>
MetricSpec makeMetric(std::string name, std::string port, std::string doc, F f) {
  using Result = std::invoke_result_t<F&, const V&>;
  return MetricSpec{std::move(name), std::move(port), std::move(doc),
                    [f = std::move(f)](const Value& v) mutable {
                      return static_cast<double>(f(dynamic_cast<const V&>(v)));
                    },
                    std::is_integral_v<Result>};
}

NodeType numberNode();                 // values/number_node.cpp
NodeType integerNode();                // values/integer_node.cpp
NodeType toggleNode();                 // values/toggle_node.cpp
NodeType textNode();                   // values/text_node.cpp
NodeType choiceNode();                 // values/choice_node.cpp
NodeType pointNode();                  // values/point_node.cpp
NodeType numberListNode();             // values/number_list_node.cpp
NodeType recordNode();                 // values/record_node.cpp
NodeType mathNode();                   // values/math_node.cpp
NodeType expressionNode();             // values/expression_node.cpp
NodeType pointSetNode();               // point_set_node.cpp
NodeType weightsNode();                // weights_node.cpp
NodeType regularTriangulateNode();     // regular_triangulate_node.cpp
NodeType powerDualNode();              // power_dual_node.cpp
NodeType forceDensityNode();           // force_density_node.cpp
NodeType heightSolveNode();            // height_solve_node.cpp
NodeType loadsNode();                  // loads/loads_node.cpp
NodeType cimcSmoothNode();             // cimc_smooth_node.cpp
NodeType odtRemeshNode();              // odt_remesh_node.cpp
NodeType qpEditNode();                 // qp_edit_node.cpp
NodeType fitWeightsNode();             // fit_weights_node.cpp
NodeType weightsFromReciprocalNode();  // weights_from_reciprocal_node.cpp
NodeType importNetworkNode();          // import_network_node.cpp
NodeType envelopeNode();               // assessment/envelope_node.cpp
NodeType thrustInEnvelopeNode();       // assessment/thrust_in_envelope_node.cpp

}  // namespace vaultgraph::nodes
