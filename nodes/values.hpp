// The domain value types that flow between the thrust-network nodes. Each wraps a plain
// geometry result and shares (does not copy) what it was computed from, so that a node needs
// only its one input:
//
//   PointSet ─▶ Weights ─▶ Triangulation ─▶ PowerDiagram ─▶ ForceDensities ─▶ ThrustNetwork
//
// (Weights shares its PointSet; a PowerDiagram holds its Triangulation; ForceDensities share
// their PowerDiagram; a ThrustNetwork shares its ForceDensities.) JSON forms and file exports
// are documented in docs/formats.md.
#pragma once

#include <memory>
#include <mutex>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star.hpp"
#include "geometry/equilibrium/network_metrics.hpp"
#include "geometry/equilibrium/polygon_network.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/point_set.hpp"
#include "geometry/triangulation/triangulation.hpp"
#include "vaultgraph/engine/value.hpp"
#include "vaultgraph/engine/value_arrays.hpp"

namespace vaultgraph::nodes {

/// Sites, boundary loops, supports; optionally the faces of a given initial mesh.
struct PointSetValue final : Value {
  geometry::PointSet points;
  std::vector<geometry::Face> initialFaces;  ///< non-empty when read from a mesh file
  static constexpr std::string_view kTypeName = "PointSet";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override;
  std::optional<std::string> firstNonFinite() const override;
};

/// One weight per point (power distance |x - p_i|^2 - w_i).
struct WeightsValue final : Value {
  std::shared_ptr<const PointSetValue> points;
  geometry::VertexData<double> weights;
  static constexpr std::string_view kTypeName = "Weights";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override;
  std::optional<std::string> firstNonFinite() const override;
};

/// A (locally) regular triangulation. Exports its JSON streamed, OBJ and binary PLY (z = 0),
/// and SVG (with its power diagram; an error when the triangulation has none).
struct TriangulationValue final : Value, ArrayValue {
  geometry::Triangulation triangulation;
  static constexpr std::string_view kTypeName = "Triangulation";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override;
  std::optional<std::string> firstNonFinite() const override;
  std::vector<ValueExport> exports() const override;
  std::vector<ValueArray> arrays() const override;
  nlohmann::json nonArrayJson() const override;
};

/// The power dual of a triangulation (holds the triangulation). Exports SVG. Its arrays are
/// the triangulation's plus circumcenters, edges, dual_edges ({m, 2, 2}), power_cell_areas
/// and the JSON's power_cells as power_cell_offsets (#V + 1) and power_cell_points ({P, 2}):
/// the studio's force diagram comes as these, not as JSON text.
struct PowerDiagramValue final : Value, ArrayValue {
  geometry::PowerDiagram diagram;
  static constexpr std::string_view kTypeName = "PowerDiagram";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override;
  std::optional<std::string> firstNonFinite() const override;
  std::vector<ValueExport> exports() const override;
  std::vector<ValueArray> arrays() const override;
  nlohmann::json nonArrayJson() const override;
};

/// Force densities per edge, and their summary: r_e = *1_e of a power diagram's edges, or
/// the q of an imported polygonal network (then `dual` is null and `network` is set).
struct ForceDensitiesValue final : Value {
  std::shared_ptr<const PowerDiagramValue> dual;
  std::shared_ptr<const geometry::PolygonNetwork> network;
  const geometry::EdgeData<geometry::Edge>& edges() const;
  geometry::EdgeData<double> densities;
  geometry::ForceDensitySummary summary;  ///< over interior edges
  static constexpr std::string_view kTypeName = "ForceDensities";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override;
  std::optional<std::string> firstNonFinite() const override;
  std::vector<ValueExport> exports() const override;
};

/// The solved thrust network. Exports its JSON streamed, OBJ, binary PLY, SVG (for
/// power-diagram networks) and COMPAS mesh JSON (`NAME.compas.json`).
struct NetworkValue final : Value, ArrayValue {
  std::shared_ptr<const ForceDensitiesValue> densities;
  geometry::ThrustNetwork network;
  static constexpr std::string_view kTypeName = "ThrustNetwork";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override;
  std::optional<std::string> firstNonFinite() const override;
  std::vector<ValueExport> exports() const override;
  std::vector<ValueArray> arrays() const override;
  nlohmann::json nonArrayJson() const override;
  /// network_metrics(network), computed at the first call: HeightSolve's 14 metrics of the
  /// network all read it, and a host asks for all of them after every evaluation.
  const geometry::NetworkMetrics& metrics() const;

 private:
  mutable std::once_flag metricsOnce_;
  mutable geometry::NetworkMetrics metrics_;
};

/// A network as COMPAS mesh JSON (opens in COMPAS / RhinoVAULT; see compas_json.cpp).
void writeCompasMeshJson(std::ostream& out, const NetworkValue& network);

/// NAME.json of a network / triangulation streamed without a JSON document: the same bytes
/// as writeJson(value.toJson()) plus a newline (streamed_json.cpp).
void writeNetworkJson(std::ostream& out, const NetworkValue& network);
void writeTriangulationJson(std::ostream& out, const geometry::Triangulation& triangulation);

/// A triangulation's JSON members that are not its arrays (loops, flips, method, ...).
nlohmann::json triangulationNonArrayJson(const geometry::Triangulation& triangulation);

/// "cgal_regular", "constrained_delaunay_flips", "given_mesh_flips".
const char* triangulationMethodName(geometry::TriangulationMethod method);

/// The weights of the force diagram scaled by the network's lambda (Phi -> lambda Phi).
std::vector<double> scaledWeights(const NetworkValue& network);
/// The `units` member of each value's JSON (docs/conventions.md, "Units in the JSON"): the
/// unit of every member that holds measured numbers, by member name ("segments.a" for a
/// member of the objects in an array), "1" when dimensionless; integers (counts, indices) and
/// flags have none. The network's also keeps the base units by kind ("length", "force", ...).
nlohmann::json networkUnitsJson();
nlohmann::json pointSetUnitsJson();
nlohmann::json triangulationUnitsJson();
nlohmann::json diagramUnitsJson();
/// The support loops of a network (network_metrics.hpp) as [{vertices, thrust, resultant}].
nlohmann::json supportLoopsJson(const geometry::ThrustNetwork& network);

/// The summary as JSON: {min, max, mean, median, negative, count, histogram, bin_width, units}.
nlohmann::json summaryJson(const geometry::ForceDensitySummary& s);

}  // namespace vaultgraph::nodes
