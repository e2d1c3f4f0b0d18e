// The `Loads` value: a load model with units (nodes/geometry/loads/load_model.hpp), made by
// the Loads node and read by HeightSolve. Independent of any mesh: HeightSolve resolves it
// on the network it solves.
#pragma once

#include "geometry/loads/load_model.hpp"
#include "vaultgraph/engine/value.hpp"

namespace vaultgraph::nodes {

struct LoadsValue final : Value {
  geometry::LoadModel model;
  static constexpr std::string_view kTypeName = "Loads";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  /// {"cases": [{factor, self_weight: {thickness, density}, plan_pressure, ...}], "units"}
  nlohmann::json toJson() const override;
};

/// The default load case (the Loads node's defaults, and HeightSolve's load when no `loads`
/// input is linked): the self-weight of 0.1 m of masonry at 20 kN/m^3 (2 kN/m^2 of surface).
constexpr double kDefaultThickness = 0.1;  // m
constexpr double kDefaultDensity = 20.0;   // kN/m^3
geometry::LoadCase defaultLoadCase();

/// The units of load models: {"thickness": "m", "density": "kN/m^3", ...}.
nlohmann::json loadUnitsJson();

}  // namespace vaultgraph::nodes
