// Which files `run --out` writes for each output: the format names a user chooses from
// (json, obj, ply, svg, compas, glb; kOutputFormats), the compact default set, and `--format`
// lists. A value writes the chosen formats it knows; every value knows "json".
#pragma once

#include <optional>
#include <string>
#include <vector>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

/// Written when neither `--format` nor the output's "formats" chooses: the full JSON and the
/// binary PLY (the mesh with every per-vertex and per-edge quantity, about a third of the
/// JSON's size). OBJ, SVG and COMPAS JSON are asked for by name (docs/formats.md).
std::vector<std::string> defaultFormats();

/// Parses a `--format` list: "json,ply" or "all". Returns nullopt and sets `error` when a name
/// is unknown, listed twice, or the list is empty.
std::optional<std::vector<std::string>> parseFormatList(const std::string& text,
                                                        std::string& error);

/// The format name of an export: its extension up to the first dot ("compas.json" -> compas).
std::string formatOf(const ValueExport& e);

}  // namespace vaultgraph::cli
