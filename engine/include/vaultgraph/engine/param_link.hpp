// Params driven by links (`"inputs": {"nx": "n.value"}`, docs/graph-format.md): which params
// can be linked, which output types may drive which param kinds (checked when a graph is
// loaded), and the check of a linked value when the node is evaluated.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <string_view>

#include "vaultgraph/engine/node_type.hpp"

namespace vaultgraph {

/// Why `param` of `type` cannot be linked ("" when it can): its ParamSpec::notLinkable, or an
/// input of the same name (that name in "inputs" links the input).
std::string paramLinkBlocker(const NodeType& type, const ParamSpec& param);

/// Whether an output of type `outputType` may drive a param of `kind`: Number and Integer
/// outputs drive number / integer params, Bool drives bool, String drives string / enum /
/// path, NumberList drives number list, and every JSON-like type (those, Point, Record)
/// drives json.
bool linkCanDrive(ParamKind kind, std::string_view outputType);

/// The output types that may drive `kind`, for messages ("a Number or an Integer").
std::string linkDriverTypes(ParamKind kind);

/// Why a linked param cannot be set (by --set, --vary, a session or a host): "param 'nx'
/// is driven by the link 'n.value'; set a param upstream of it instead".
std::string linkedParamSetMessage(const std::string& param, const std::string& link);

/// The range of a Number / Integer param as written in messages: "[0, 100]", "[1, inf]".
std::string paramRangeText(const ParamSpec& param);

/// The value `linked` (from link `link`) as the canonical value of `param`, checked like a
/// value in the file (integral, range, choices, the param's own check; a path must name a
/// readable file under `baseDir`). On failure returns null and sets `error` to a message
/// naming the param, the link, the value and the range.
nlohmann::json checkLinkedParam(const ParamSpec& param, const Value& linked,
                                const std::string& link, const std::string& baseDir,
                                std::string& error);

}  // namespace vaultgraph
