// Slider metadata of the Number and Integer value nodes: optional `min`, `max`, `step`
// params that hosts and the viewer build sliders from, and the check that `value` lies
// within [min, max].
#pragma once

#include <optional>
#include <vector>

#include "vaultgraph/engine/node_type.hpp"

namespace vaultgraph::nodes {

/// The params `min`, `max` and `step` (of `kind`: Number or Integer), none set by default.
std::vector<ParamSpec> sliderParams(ParamKind kind);

/// NodeType::checkParams for a node with `value` and sliderParams: min <= max, and value
/// within [min, max] when it is known (a linked value is checked at evaluation).
std::optional<ParamProblem> checkSlider(const nlohmann::json& params);

}  // namespace vaultgraph::nodes
