// The node reference, generated from the descriptors so that it never drifts from the code:
// `vaultgraph nodes` prints it, docs/nodes.md is rendered from it (a test checks it is
// current).
#pragma once

#include <nlohmann/json.hpp>
#include <string>

#include "vaultgraph/engine/registry.hpp"

namespace vaultgraph {

/// One node type as JSON: name, version, summary, doc, inputs, outputs, params.
nlohmann::json nodeTypeJson(const NodeType& type);
/// One param descriptor as JSON: name, kind, doc, required, and default, min, max, choices
/// when it has them (the form `describe` and the node reference share).
nlohmann::json paramSpecJson(const ParamSpec& param);
/// One node type as a Markdown section.
std::string nodeTypeMarkdown(const NodeType& type);
/// The whole reference (a title, an index, one section per type) as Markdown.
std::string nodeReferenceMarkdown(const Registry& registry);

}  // namespace vaultgraph
