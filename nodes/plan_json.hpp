// The PointSet node's `domain` in JSON: a rectangle, or an outer loop and holes, each a point
// list or a primitive (polygon, circle, arc) with its own spacing, support and sag (issue 13
// §4), read into a geometry::Plan. No geometry is computed here.
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "geometry/input/plan.hpp"

namespace vaultgraph::nodes {

/// "" when `v` is a valid domain, else what is wrong (naming the loop and key).
std::string checkPlanDomain(const nlohmann::json& v);
/// The plan of a checked domain (throws std::runtime_error naming the problem otherwise).
geometry::Plan planFromJson(const nlohmann::json& v);
/// A domain file: JSON as the `domain` param, or CSV (the outer loop's corners).
geometry::Plan readPlanFile(const std::string& path);

}  // namespace vaultgraph::nodes
