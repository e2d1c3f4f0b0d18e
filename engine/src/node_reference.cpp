// Renders node type descriptors as JSON and Markdown (see node_reference.hpp).
#include "vaultgraph/engine/node_reference.hpp"
#include "vaultgraph/engine/param_link.hpp"

#include <cctype>
#include <cstdint>
#include <sstream>

namespace vaultgraph {

namespace {
nlohmann::json portJson(const PortSpec& p, bool input) {
  nlohmann::json j = {{"name", p.name}, {"type", p.type}, {"doc", p.doc}};
  if (input) j["required"] = p.required;
  return j;
}

/// A min / max bound as JSON: an integer for Integer params (5000, not 5000.0).
nlohmann::json boundJson(const ParamSpec& p, double bound) {
  if (p.kind == ParamKind::Integer) return static_cast<std::int64_t>(bound);
  return bound;
}

/// A param in the node reference: its descriptor, and whether (or why not) it can be linked.
nlohmann::json paramJson(const NodeType& t, const ParamSpec& p) {
  nlohmann::json j = paramSpecJson(p);
  const std::string blocker = paramLinkBlocker(t, p);
  j["linkable"] = blocker.empty();
  if (!blocker.empty()) j["not_linkable"] = blocker;
  return j;
}

std::string cell(std::string s) {
  std::string out;
  for (char c : s) {
    if (c == '|')
      out += "\\|";
    else if (c == '\n')
      out += ' ';
    else
      out += c;
  }
  return out;
}

std::string paramConstraint(const ParamSpec& p) {
  std::ostringstream out;
  if (!p.choices.empty()) {
    for (std::size_t i = 0; i < p.choices.size(); ++i)
      out << (i ? ", " : "") << '`' << p.choices[i] << '`';
  } else if (p.min || p.max) {
    out << (p.min ? boundJson(p, *p.min).dump() : "-inf") << " … "
        << (p.max ? boundJson(p, *p.max).dump() : "inf");
  }
  return out.str();
}
}  // namespace

nlohmann::json paramSpecJson(const ParamSpec& p) {
  nlohmann::json j = {{"name", p.name},
                      {"kind", std::string(paramKindName(p.kind))},
                      {"doc", p.doc},
                      {"required", p.required}};
  if (!p.defaultValue.is_null()) j["default"] = p.defaultValue;
  if (p.min) j["min"] = boundJson(p, *p.min);
  if (p.max) j["max"] = boundJson(p, *p.max);
  if (!p.choices.empty()) j["choices"] = p.choices;
  return j;
}

nlohmann::json nodeTypeJson(const NodeType& t) {
  nlohmann::json j = {
      {"name", t.name}, {"version", t.version}, {"summary", t.summary}, {"doc", t.doc}};
  j["inputs"] = nlohmann::json::array();
  for (const PortSpec& p : t.inputs)
    j["inputs"].push_back(portJson(p, true));
  if (t.moreInputs) j["more_inputs"] = portJson(*t.moreInputs, false);
  j["outputs"] = nlohmann::json::array();
  for (const PortSpec& p : t.outputs)
    j["outputs"].push_back(portJson(p, false));
  j["params"] = nlohmann::json::array();
  for (const ParamSpec& p : t.params)
    j["params"].push_back(paramJson(t, p));
  j["metrics"] = nlohmann::json::array();
  for (const MetricSpec& m : t.metrics)
    j["metrics"].push_back(
        {{"name", m.name}, {"port", m.port}, {"doc", m.doc}, {"integer", m.integer}});
  return j;
}

std::string nodeTypeMarkdown(const NodeType& t) {
  std::ostringstream out;
  out << "## " << t.name << "\n\n";
  out << "*" << t.summary << "* (version " << t.version << ")\n\n";
  if (!t.doc.empty()) out << t.doc << "\n\n";
  if (!t.inputs.empty() || t.moreInputs) {
    out << "**Inputs**\n\n| name | type | required | description |\n|---|---|---|---|\n";
    for (const PortSpec& p : t.inputs)
      out << "| `" << p.name << "` | " << p.type << " | " << (p.required ? "yes" : "no") << " | "
          << cell(p.doc) << " |\n";
    if (const auto& m = t.moreInputs)
      out << "| any other name (`" << m->name << "`) | " << m->type << " | no | " << cell(m->doc)
          << " |\n";
    out << "\n";
  }
  if (!t.outputs.empty()) {
    out << "**Outputs**\n\n| name | type | description |\n|---|---|---|\n";
    for (const PortSpec& p : t.outputs)
      out << "| `" << p.name << "` | " << p.type << " | " << cell(p.doc) << " |\n";
    out << "\n";
  }
  if (!t.params.empty()) {
    out << "**Params** (each can be driven by a link, `\"inputs\": {\"PARAM\": \"node.port\"}`, "
           "unless its row says why not)\n\n"
           "| name | kind | default | range / choices | description |\n"
           "|---|---|---|---|---|\n";
    for (const ParamSpec& p : t.params) {
      const std::string blocker = paramLinkBlocker(t, p);
      out << "| `" << p.name << "` | " << paramKindName(p.kind) << " | "
          << (p.required                 ? "required"
              : p.defaultValue.is_null() ? "—"
                                         : "`" + cell(p.defaultValue.dump()) + "`")
          << " | " << paramConstraint(p) << " | " << cell(p.doc)
          << (blocker.empty() ? "" : " *Not linkable: " + cell(blocker) + ".*") << " |\n";
    }
    out << "\n";
  }
  if (!t.metrics.empty()) {
    out << "**Metrics** (for sweeps: `--metric NAME=node.PORT:METRIC`)\n\n"
           "| metric | of output | description |\n|---|---|---|\n";
    for (const MetricSpec& m : t.metrics)
      out << "| `" << m.name << "` | `" << m.port << "` | " << cell(m.doc) << " |\n";
    out << "\n";
  }
  return out.str();
}

std::string nodeReferenceMarkdown(const Registry& registry) {
  std::ostringstream out;
  out << "# Node reference\n\n"
         "Generated from the node descriptors by `vaultgraph nodes --markdown`; do not edit by "
         "hand (`make docs` regenerates it, a test checks that it is current).\n\n";
  for (const NodeType* t : registry.types()) {
    std::string anchor = t->name;
    for (char& c : anchor)
      c = char(std::tolower(static_cast<unsigned char>(c)));
    out << "- [" << t->name << "](#" << anchor << "): " << t->summary << "\n";
  }
  out << "\n";
  for (const NodeType* t : registry.types())
    out << nodeTypeMarkdown(*t);
  return out.str();
}

}  // namespace vaultgraph
