// How nodes take loads from a Loads node: the check of the removed JSON `loads` param (an
// error that names the Loads node to write instead) and a load model held fixed on a power
// diagram (the processing nodes CIMCSmooth and ODTRemesh, which evaluate loads once).
#pragma once

#include <functional>
#include <nlohmann/json.hpp>
#include <string>

#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/loads/load_model.hpp"

namespace vaultgraph::nodes {

/// The Loads node params that give the loads of an old `loads` param value: a number, list
/// or expression -> mode per_vertex; {"per_power_cell_area": c} -> mode per_power_cell_area;
/// {"pressure": f} -> plan_pressure; {"self_weight": {...}, "tributary": ...} -> thickness,
/// density, tributary.
nlohmann::json loadsNodeParamsFor(const nlohmann::json& old);

/// The check of a removed `loads` param: always an error ("was removed: ... Write instead a
/// node "ld": {"type": "Loads", ...}"); `without` says what the node takes without a loads
/// input.
std::function<std::string(const nlohmann::json&)> removedLoadsParam(std::string without);

/// The loads F (#V) of a model on the diagram's triangulation, held fixed: resolved with the
/// heights at 0 (self-weight and surface pressure on the plan area, fill up to its level).
/// A number per vertex loads the unsupported vertices. Throws std::runtime_error naming
/// `what`.
geometry::VertexData<double> fixedLoadsOn(const geometry::LoadModel& model,
                                          const geometry::PowerDiagram& d, const std::string& what);

}  // namespace vaultgraph::nodes
