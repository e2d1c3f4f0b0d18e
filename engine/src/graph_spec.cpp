// Loading and validating a graph file. Every check that can be made before a node runs is
// made here, and every error found is reported (not only the first). See graph_spec.hpp.
#include "vaultgraph/engine/graph_spec.hpp"
#include "subgraph.hpp"
#include "vaultgraph/engine/input_file.hpp"
#include "vaultgraph/engine/param_link.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <queue>
#include <set>
#include <sstream>
#include <unordered_map>

namespace vaultgraph {

namespace {

using nlohmann::json;

std::string describe(const json& v) {
  switch (v.type()) {
    case json::value_t::null:
      return "null";
    case json::value_t::boolean:
      return std::string("a bool (") + (v.get<bool>() ? "true" : "false") + ")";
    case json::value_t::string: {
      std::string s = v.get<std::string>();
      if (s.size() > 40) s = s.substr(0, 37) + "...";
      return "a string (\"" + s + "\")";
    }
    case json::value_t::array:
      return "an array";
    case json::value_t::object:
      return "an object";
    case json::value_t::number_float:
      return "a number (" + v.dump() + ")";
    default:
      return "an integer (" + v.dump() + ")";
  }
}

std::string formatNumber(double d) {
  std::ostringstream out;
  out << d;
  return out.str();
}

/// A bound as written in messages: integers of Integer params in full (1000000, not 1e+06).
std::string boundText(const ParamSpec& spec, double bound) {
  if (spec.kind == ParamKind::Integer) return std::to_string(static_cast<std::int64_t>(bound));
  return formatNumber(bound);
}

bool inRange(const ParamSpec& spec, double d) {
  return (!spec.min || d >= *spec.min) && (!spec.max || d <= *spec.max);
}

bool isIdentifier(std::string_view s) {
  if (s.empty()) return false;
  auto alpha = [](char c) { return (c >= 'a' && c <= 'z') || (c >= 'A' && c <= 'Z') || c == '_'; };
  if (!alpha(s[0])) return false;
  for (char c : s)
    if (!alpha(c) && !(c >= '0' && c <= '9') && c != '-') return false;
  return true;
}

std::optional<PortRef> parsePortRef(const std::string& s) {
  auto dot = s.find('.');
  if (dot == std::string::npos || s.find('.', dot + 1) != std::string::npos) return std::nullopt;
  PortRef r{s.substr(0, dot), s.substr(dot + 1)};
  if (r.node.empty() || r.port.empty()) return std::nullopt;
  return r;
}

std::string joinNames(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out;
}

template <class Specs>
std::vector<std::string> namesOf(const Specs& specs) {
  std::vector<std::string> out;
  for (const auto& s : specs)
    out.push_back(s.name);
  return out;
}

class Validator {
 public:
  Validator(const std::string& file, const Registry& registry, LocatedJson source,
            IncludeContext& context)
      : registry_(registry), context_(context) {
    spec_.file = file;
    std::error_code ec;
    std::filesystem::path dir = std::filesystem::path(file).parent_path();
    if (file.empty() || file.front() == '<' || dir.empty()) dir = std::filesystem::current_path(ec);
    spec_.baseDir = dir.string();
    spec_.source = std::move(source);
    diags_ = spec_.source.diagnostics;
  }

  GraphSpec run() {
    if (!spec_.source.syntaxOk) throw GraphError(diags_);
    const json& root = spec_.source.value;
    if (!root.is_object()) {
      error("", "", "a graph file must be a JSON object, found " + describe(root));
      throw GraphError(diags_);
    }
    checkTopLevel(root);
    if (root.contains("nodes")) checkNodes(root["nodes"]);
    for (std::size_t i = 0; i < spec_.nodes.size(); ++i)
      byId_[spec_.nodes[i].id] = i;
    checkLinks();
    if (root.contains("outputs")) checkOutputs(root["outputs"]);
    if (root.contains("inputs")) checkGraphInputs(root["inputs"]);
    if (root.contains("sweep")) spec_.sweep = root["sweep"];
    checkCycles();
    if (!diags_.empty() || !included_.empty()) {
      for (Diagnostic& d : diags_)  // e.g. duplicate keys found by the parser
        if (d.node.empty() && d.pointer.rfind("/nodes/", 0) == 0) {
          std::string rest = d.pointer.substr(7);
          std::string id = rest.substr(0, rest.find('/'));
          if (knownIds_.count(id)) d.node = id;  // (ids with '~' or '/' are invalid anyway)
        }
      // sorted by their place in this file; a sub-graph's errors at the node that includes it
      std::vector<std::pair<SourceLoc, Diagnostic>> all;
      for (Diagnostic& d : diags_)
        all.emplace_back(d.at, std::move(d));
      for (auto& entry : included_)
        all.push_back(std::move(entry));
      std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) {
        return std::tie(a.first.line, a.first.col) < std::tie(b.first.line, b.first.col);
      });
      std::vector<Diagnostic> sorted;
      for (auto& [at, d] : all)
        sorted.push_back(std::move(d));
      throw GraphError(sorted);
    }
    orderTopologically();
    return std::move(spec_);
  }

 private:
  void error(const std::string& pointer, const std::string& node, const std::string& message) {
    diags_.push_back({spec_.source.locate(pointer), pointer, node, message});
  }

  void checkTopLevel(const json& root) {
    static const std::vector<std::string> kKeys = {"vaultgraph", "description", "nodes",   "inputs",
                                                   "outputs",    "sweep",       "metadata"};
    for (auto it = root.begin(); it != root.end(); ++it)
      if (std::find(kKeys.begin(), kKeys.end(), it.key()) == kKeys.end())
        error(appendPointer("", it.key()), "",
              "unknown top-level key '" + it.key() + "'" + didYouMean(it.key(), kKeys));
    if (!root.contains("vaultgraph")) {
      error("", "",
            "missing format version: add \"vaultgraph\": " + std::to_string(kGraphFormatVersion));
    } else {
      const json& v = root["vaultgraph"];
      if (!v.is_number_integer())
        error("/vaultgraph", "", "format version must be an integer, found " + describe(v));
      else if (v.get<std::int64_t>() != kGraphFormatVersion)
        error("/vaultgraph", "",
              "unsupported format version " + v.dump() + " (this build reads version " +
                  std::to_string(kGraphFormatVersion) + ")");
    }
    if (root.contains("description") && !root["description"].is_string())
      error("/description", "", "description must be a string");
    if (!root.contains("nodes")) error("", "", "missing \"nodes\" object");
    if (!root.contains("outputs")) error("", "", "missing \"outputs\" object");
  }

  void checkNodes(const json& nodes) {
    if (!nodes.is_object()) {
      error("/nodes", "", "\"nodes\" must be an object keyed by node id, found " + describe(nodes));
      return;
    }
    for (auto it = nodes.begin(); it != nodes.end(); ++it)
      checkNode(it.key(), it.value());
  }

  void checkNode(const std::string& id, const json& n) {
    const std::string ptr = appendPointer("/nodes", id);
    knownIds_.insert(id);
    if (!isIdentifier(id))
      error(ptr, id,
            "invalid node id '" + id +
                "': use letters, digits, '_' and '-', starting with a letter or '_'");
    if (!n.is_object()) {
      error(ptr, id, "a node must be an object with a \"type\", found " + describe(n));
      return;
    }
    static const std::vector<std::string> kKeys = {"type", "params", "inputs", "description"};
    for (auto it = n.begin(); it != n.end(); ++it)
      if (std::find(kKeys.begin(), kKeys.end(), it.key()) == kKeys.end())
        error(appendPointer(ptr, it.key()), id,
              "unknown key '" + it.key() + "' in node" + didYouMean(it.key(), kKeys));
    if (!n.contains("type")) {
      error(ptr, id, "node has no \"type\"");
      return;
    }
    if (!n["type"].is_string()) {
      error(ptr + "/type", id, "\"type\" must be a string, found " + describe(n["type"]));
      return;
    }
    const std::string typeName = n["type"].get<std::string>();
    const NodeType* type = registry_.find(typeName);
    if (!type && typeName == kGraphNodeType) {
      includeSubgraph(id, n, ptr);
      return;
    }
    if (!type) {
      std::vector<std::string> names{kGraphNodeType};
      for (const NodeType* t : registry_.types())
        names.push_back(t->name);
      error(ptr + "/type", id,
            "unknown node type '" + typeName + "'" + didYouMean(typeName, names));
      return;
    }
    NodeSpec node;
    node.id = id;
    node.type = type;
    node.pointer = ptr;
    static const json kNone = json::object();
    const json& inputs = n.contains("inputs") ? n["inputs"] : kNone;
    node.params = checkParams(node, n.contains("params") ? n["params"] : json::object(),
                              linkedParamNames(*type, inputs));
    if (n.contains("inputs")) checkInputs(node, inputs);
    spec_.nodes.push_back(std::move(node));
  }

  /// A Graph node: the sub-graph's nodes join this graph as "ID/NODE" (subgraph.hpp).
  void includeSubgraph(const std::string& id, const json& n, const std::string& ptr) {
    SubgraphExpansion e = expandSubgraph(id, n, ptr, spec_, registry_, context_);
    const SourceLoc at = spec_.source.locate(ptr);
    for (Diagnostic& d : e.errors) {
      if (d.at.file == spec_.file)
        diags_.push_back(std::move(d));
      else
        included_.emplace_back(at, std::move(d));
    }
    for (NodeSpec& node : e.nodes) {
      knownIds_.insert(node.id);
      spec_.nodes.push_back(std::move(node));
    }
    spec_.paramAliases.insert(e.paramAliases.begin(), e.paramAliases.end());
    linkPointers_.insert(e.linkPointers.begin(), e.linkPointers.end());
    for (const auto& [output, ref] : e.outputs)
      spec_.portAliases[id + "." + output] = ref;
    if (!e.nodes.empty() || e.errors.empty()) {  // the sub-graph was read: its outputs are known
      const json* params = n.contains("params") ? &n["params"] : nullptr;
      instances_[id] = {params && params->contains("file") && (*params)["file"].is_string()
                            ? (*params)["file"].get<std::string>()
                            : std::string(),
                        std::move(e.outputs)};
    }
  }

  /// A link "INSTANCE.OUTPUT" to a sub-graph's output becomes a link to the flattened port;
  /// false (with an error) when the sub-graph has no such output.
  bool resolveInstanceOutput(PortRef& ref, const std::string& at, const std::string& nodeId,
                             const std::string& what) {
    auto inst = instances_.find(ref.node);
    if (inst == instances_.end()) return true;
    auto out = inst->second.outputs.find(ref.port);
    if (out != inst->second.outputs.end()) {
      ref = out->second;
      return true;
    }
    std::vector<std::string> names;
    for (const auto& [name, r] : inst->second.outputs)
      names.push_back(name);
    error(at, nodeId,
          what + " links to '" + ref.str() + "', but graph '" + inst->second.file + "' (node '" +
              ref.node + "') has no output '" + ref.port + "'" + didYouMean(ref.port, names));
    return false;
  }

  void checkGraphInputs(const json& inputs) {
    if (!inputs.is_object()) {
      error("/inputs", "", "\"inputs\" must be an object, found " + describe(inputs));
      return;
    }
    static const std::vector<std::string> kKeys = {"param", "doc"};
    for (auto it = inputs.begin(); it != inputs.end(); ++it) {
      const std::string at = appendPointer("/inputs", it.key());
      if (!isIdentifier(it.key())) {
        error(at, "", "invalid input name '" + it.key() + "': use letters, digits, '_' and '-'");
        continue;
      }
      const json& entry = it.value();
      if (!entry.is_object() || !entry.contains("param") || !entry["param"].is_string()) {
        error(at, "", "input '" + it.key() + "' must be {\"param\": \"node.param\", \"doc\": ...}");
        continue;
      }
      for (auto k = entry.begin(); k != entry.end(); ++k)
        if (std::find(kKeys.begin(), kKeys.end(), k.key()) == kKeys.end())
          error(appendPointer(at, k.key()), "",
                "unknown key '" + k.key() + "' in input '" + it.key() + "'" +
                    didYouMean(k.key(), kKeys));
      if (entry.contains("doc") && !entry["doc"].is_string())
        error(at + "/doc", "", "the doc of input '" + it.key() + "' must be a string");
      const std::string address = spec_.resolveParamAddress(entry["param"].get<std::string>());
      const auto dot = address.find('.');
      const NodeSpec* target = dot == std::string::npos ? nullptr : node(address.substr(0, dot));
      if (!target) {
        error(at + "/param", "",
              "input '" + it.key() + "' names param '" + address + "' of no node" +
                  (dot == std::string::npos
                       ? std::string(" (write \"node.param\")")
                       : didYouMean(address.substr(0, dot), {knownIds_.begin(), knownIds_.end()})));
        continue;
      }
      if (!target->type->findParam(address.substr(dot + 1))) {
        error(at + "/param", target->id,
              "input '" + it.key() + "' names unknown param '" + address.substr(dot + 1) + "' of " +
                  target->type->name +
                  didYouMean(address.substr(dot + 1), namesOf(target->type->params)));
        continue;
      }
      spec_.inputs[it.key()] = {address, entry.value("doc", std::string())};
    }
  }

  /// The names in a node's "inputs" that link params (params of the type, not inputs).
  static std::set<std::string> linkedParamNames(const NodeType& type, const json& inputs) {
    std::set<std::string> names;
    if (!inputs.is_object()) return names;
    for (auto it = inputs.begin(); it != inputs.end(); ++it)
      if (!type.findInput(it.key()) && type.findParam(it.key())) names.insert(it.key());
    return names;
  }

  /// Checks the given params; a param in `linked` gets its value at evaluation, so it takes
  /// no default, needs no value when required and may not be given as well.
  json checkParams(const NodeSpec& node, const json& given, const std::set<std::string>& linked) {
    const std::string ptr = node.pointer + "/params";
    json params = json::object();
    if (!given.is_object()) {
      error(ptr, node.id, "\"params\" must be an object, found " + describe(given));
      return params;
    }
    for (auto it = given.begin(); it != given.end(); ++it) {
      const ParamSpec* spec = node.type->findParam(it.key());
      if (!spec) {
        error(appendPointer(ptr, it.key()), node.id,
              "unknown param '" + it.key() + "' of " + node.type->name +
                  didYouMean(it.key(), namesOf(node.type->params)));
        continue;
      }
      if (linked.count(it.key())) {
        error(appendPointer(node.pointer + "/inputs", it.key()), node.id,
              "param '" + it.key() +
                  "' is both given in \"params\" and linked in \"inputs\": " + "keep one");
        continue;
      }
      std::string why;
      json value = canonicalParam(*spec, it.value(), why);
      if (why.empty() && spec->kind == ParamKind::Path) why = checkPath(value);
      if (!why.empty())
        error(appendPointer(ptr, it.key()), node.id, "param '" + it.key() + "' " + why);
      else
        params[it.key()] = std::move(value);
    }
    for (const ParamSpec& spec : node.type->params) {
      if (params.contains(spec.name) || given.contains(spec.name) || linked.count(spec.name))
        continue;
      if (spec.required)
        error(given.empty() ? node.pointer : ptr, node.id,
              "missing required param '" + spec.name + "' (" +
                  std::string(paramKindName(spec.kind)) + ")");
      else if (!spec.defaultValue.is_null()) {
        std::string why;
        params[spec.name] = canonicalParam(spec, spec.defaultValue, why);
      }
    }
    for (auto it = given.begin(); it != given.end(); ++it) {  // given, but the mode ignores it
      const ParamSpec* spec = node.type->findParam(it.key());
      if (!spec || !params.contains(it.key())) continue;
      if (std::string why = unusedParamMessage(*spec, params); !why.empty())
        error(appendPointer(ptr, it.key()), node.id, "param '" + it.key() + "' " + why);
    }
    for (const std::string& name : linked)  // linked, but the mode ignores it
      if (std::string why = unusedParamMessage(*node.type->findParam(name), params); !why.empty())
        error(appendPointer(node.pointer + "/inputs", name), node.id,
              "param '" + name + "' " + why);
    if (node.type->checkParams)
      if (std::optional<ParamProblem> p = node.type->checkParams(params))
        error(given.contains(p->param) ? appendPointer(ptr, p->param) : node.pointer, node.id,
              p->message);
    return params;
  }

  std::string checkPath(const json& value) const {
    return pathProblem(spec_.baseDir, value.get<std::string>());
  }

  void checkInputs(NodeSpec& node, const json& inputs) {
    const std::string ptr = node.pointer + "/inputs";
    if (!inputs.is_object()) {
      error(ptr, node.id, "\"inputs\" must be an object, found " + describe(inputs));
      return;
    }
    for (auto it = inputs.begin(); it != inputs.end(); ++it) {
      const std::string at = appendPointer(ptr, it.key());
      const ParamSpec* param =
          node.type->findInput(it.key()) ? nullptr : node.type->findParam(it.key());
      const bool isInput = !param && (node.type->findInput(it.key()) || node.type->moreInputs);
      if (isInput && !node.type->findInput(it.key()) && !isIdentifier(it.key())) {
        error(at, node.id,
              "invalid input name '" + it.key() + "': use letters, digits, '_' and '-'");
        continue;
      }
      if (!isInput && !param) {
        std::vector<std::string> names = namesOf(node.type->inputs);
        for (const ParamSpec& p : node.type->params)  // once: Math's b is both
          if (std::find(names.begin(), names.end(), p.name) == names.end()) names.push_back(p.name);
        error(at, node.id,
              "unknown input or param '" + it.key() + "' of " + node.type->name +
                  didYouMean(it.key(), names));
        continue;
      }
      const std::string what = (isInput ? "input '" : "param '") + it.key() + "'";
      if (param)
        if (std::string why = paramLinkBlocker(*node.type, *param); !why.empty()) {
          error(at, node.id, what + " of " + node.type->name + " cannot be linked: " + why);
          continue;
        }
      std::optional<PortRef> ref;
      if (it.value().is_string()) ref = parsePortRef(it.value().get<std::string>());
      if (!ref) {
        error(at, node.id, what + " must be a link \"node.port\", found " + describe(it.value()));
        continue;
      }
      (isInput ? node.inputs : node.paramLinks)[it.key()] = *ref;
    }
  }

  /// The node spec of a node whose entry is valid so far, or nullptr.
  const NodeSpec* node(const std::string& id) const {
    auto it = byId_.find(id);
    return it == byId_.end() ? nullptr : &spec_.nodes[it->second];
  }

  /// Checks that `ref` names an existing output; returns its type or nullptr.
  const PortSpec* checkRef(const PortRef& ref, const std::string& at, const std::string& nodeId,
                           const std::string& what) {
    if (!knownIds_.count(ref.node)) {
      error(at, nodeId,
            what + " links to missing node '" + ref.node + "'" +
                didYouMean(ref.node, {knownIds_.begin(), knownIds_.end()}));
      return nullptr;
    }
    const NodeSpec* up = node(ref.node);
    if (!up) return nullptr;  // that node has errors of its own
    const PortSpec* port = up->type->findOutput(ref.port);
    if (!port)
      error(at, nodeId,
            what + " links to '" + ref.str() + "', but " + up->type->name + " '" + ref.node +
                "' has no output '" + ref.port + "'" +
                didYouMean(ref.port, namesOf(up->type->outputs)));
    return port;
  }

  /// A name that is both an input and a param of the node (HeightSolve's `loads`) links the
  /// input when the output's type is the input's, else the param when the type can drive it
  /// (paramLinkBlocker). The param then loses its default; giving it as well is an error.
  void routeSharedNames() {
    for (NodeSpec& n : spec_.nodes) {
      std::vector<std::string> toParam;
      for (const auto& [name, ref] : n.inputs) {
        const PortSpec* in = n.type->findInput(name);
        const ParamSpec* param = n.type->findParam(name);
        if (!in || !param || in->type == kAnyType || !paramLinkBlocker(*n.type, *param).empty())
          continue;
        const NodeSpec* up = node(ref.node);
        const PortSpec* out = up ? up->type->findOutput(ref.port) : nullptr;
        if (out && out->type != in->type && linkCanDrive(param->kind, out->type))
          toParam.push_back(name);
      }
      if (toParam.empty()) continue;
      // the node as written, in its own file (a sub-graph node's id is INSTANCE/ID there)
      const json& raw = spec_.sourceOf(n).value.at(json::json_pointer(n.pointer));
      for (const std::string& name : toParam) {
        n.paramLinks[name] = n.inputs.at(name);
        n.inputs.erase(name);
        n.params.erase(name);  // its default
        if (raw.contains("params") && raw["params"].is_object() && raw["params"].contains(name))
          error(appendPointer(n.pointer + "/inputs", name), n.id,
                "param '" + name +
                    "' is both given in \"params\" and linked in \"inputs\": " + "keep one");
      }
    }
  }

  void checkLinks() {
    routeSharedNames();
    for (NodeSpec& n : spec_.nodes) {
      for (auto& [name, ref] : n.inputs) {
        const std::string at = appendPointer(n.pointer + "/inputs", name);
        if (!resolveInstanceOutput(ref, at, n.id, "input '" + name + "'")) continue;
        const PortSpec* out = checkRef(ref, at, n.id, "input '" + name + "'");
        const PortSpec* in = n.type->findInput(name);
        if (!in) in = &*n.type->moreInputs;
        if (out && in->type != kAnyType && in->type != out->type)
          error(at, n.id,
                "type mismatch: input '" + name + "' expects a " + in->type + ", but '" +
                    ref.str() + "' is a " + out->type);
      }
      for (auto& [name, ref] : n.paramLinks) {
        auto outer = linkPointers_.find(n.id + "." + name);  // a sub-graph input linked here
        const std::string at = outer != linkPointers_.end()
                                   ? outer->second
                                   : appendPointer(n.pointer + "/inputs", name);
        if (!resolveInstanceOutput(ref, at, n.id, "param '" + name + "'")) continue;
        const PortSpec* out = checkRef(ref, at, n.id, "param '" + name + "'");
        const ParamSpec* param = n.type->findParam(name);
        if (out && !linkCanDrive(param->kind, out->type))
          error(at, n.id,
                "type mismatch: param '" + name + "' (" + std::string(paramKindName(param->kind)) +
                    ") can be driven by " + linkDriverTypes(param->kind) + ", but '" + ref.str() +
                    "' is a " + out->type);
      }
      for (const PortSpec& in : n.type->inputs)
        if (in.required && !n.inputs.count(in.name))
          error(n.pointer, n.id, "missing required input '" + in.name + "' (a " + in.type + ")");
    }
  }

  void checkOutputs(const json& outputs) {
    if (!outputs.is_object()) {
      error("/outputs", "", "\"outputs\" must be an object, found " + describe(outputs));
      return;
    }
    for (auto it = outputs.begin(); it != outputs.end(); ++it) {
      const std::string at = appendPointer("/outputs", it.key());
      if (!isIdentifier(it.key())) {
        error(at, "", "invalid output name '" + it.key() + "': use letters, digits, '_' and '-'");
        continue;
      }
      const json* port = &it.value();
      std::string portAt = at;
      if (it.value().is_object()) {  // {"port": "node.port", "formats": [...]}
        port = checkOutputObject(it.key(), it.value(), at);
        portAt = at + "/port";
        if (!port) continue;
      }
      std::optional<PortRef> ref;
      if (port->is_string()) ref = parsePortRef(port->get<std::string>());
      if (!ref) {
        error(portAt, "",
              "output '" + it.key() + "' must name a port \"node.port\", found " + describe(*port));
        continue;
      }
      if (!resolveInstanceOutput(*ref, portAt, "", "output '" + it.key() + "'")) continue;
      if (checkRef(*ref, portAt, ref->node, "output '" + it.key() + "'"))
        spec_.outputs[it.key()] = *ref;
    }
  }

  /// The long form of a graph output: checks its keys and its "formats" list (recorded in
  /// spec_.outputFormats); returns its "port" value, or nullptr when it has none.
  const json* checkOutputObject(const std::string& name, const json& entry, const std::string& at) {
    static const std::vector<std::string> kKeys = {"port", "formats"};
    for (auto it = entry.begin(); it != entry.end(); ++it)
      if (std::find(kKeys.begin(), kKeys.end(), it.key()) == kKeys.end())
        error(appendPointer(at, it.key()), "",
              "unknown key '" + it.key() + "' in output '" + name + "'" +
                  didYouMean(it.key(), kKeys));
    if (entry.contains("formats")) {
      const json& formats = entry["formats"];
      const std::string formatsAt = at + "/formats";
      const std::vector<std::string> known(kOutputFormats.begin(), kOutputFormats.end());
      if (!formats.is_array() || formats.empty()) {
        error(formatsAt, "",
              "\"formats\" of output '" + name +
                  "' must be a non-empty array of format names, found " + describe(formats));
      } else {
        std::vector<std::string> chosen;
        for (std::size_t k = 0; k < formats.size(); ++k) {
          const std::string fAt = formatsAt + "/" + std::to_string(k);
          const std::string f = formats[k].is_string() ? formats[k].get<std::string>() : "";
          if (std::find(known.begin(), known.end(), f) == known.end())
            error(fAt, "",
                  "unknown format " +
                      (formats[k].is_string() ? "'" + f + "'" : describe(formats[k])) +
                      " in output '" + name + "' (one of " + joinNames(known) + ")" +
                      didYouMean(f, known));
          else if (std::find(chosen.begin(), chosen.end(), f) != chosen.end())
            error(fAt, "", "format '" + f + "' is listed twice in output '" + name + "'");
          else
            chosen.push_back(f);
        }
        spec_.outputFormats[name] = chosen;
      }
    }
    if (!entry.contains("port")) {
      error(at, "", "output '" + name + "' has no \"port\" (the \"node.port\" it writes)");
      return nullptr;
    }
    return &entry["port"];
  }

  void checkCycles() {
    // Depth-first search over input links; a back edge closes a cycle. Iterative, so very
    // long chains cannot overflow the stack.
    std::map<std::string, int> state;  // 0 new, 1 on stack, 2 done
    std::set<std::set<std::string>> reported;
    for (const NodeSpec& root : spec_.nodes) {
      if (state[root.id]) continue;
      struct Frame {
        const NodeSpec* n;
        std::vector<const PortRef*> links;
        std::size_t next = 0;
      };
      std::vector<Frame> stack{{&root, root.links()}};
      state[root.id] = 1;
      while (!stack.empty()) {
        Frame& f = stack.back();
        if (f.next == f.links.size()) {
          state[f.n->id] = 2;
          stack.pop_back();
          continue;
        }
        const PortRef& ref = *f.links[f.next++];
        const NodeSpec* up = node(ref.node);
        if (!up) continue;
        if (state[up->id] == 1) {
          std::vector<std::string> cycle;
          auto start =
              std::find_if(stack.begin(), stack.end(), [&](const Frame& g) { return g.n == up; });
          for (auto s = start; s != stack.end(); ++s)
            cycle.push_back(s->n->id);
          std::set<std::string> members(cycle.begin(), cycle.end());
          if (!reported.insert(members).second) continue;
          // Report in data-flow order: each node feeds the next.
          std::reverse(cycle.begin(), cycle.end());
          std::string path;
          for (const std::string& id : cycle)
            path += id + " -> ";
          path += cycle.front();
          const std::string first = *std::min_element(cycle.begin(), cycle.end());
          error(node(first)->pointer, first, "cycle: " + path);
        } else if (state[up->id] == 0) {
          state[up->id] = 1;
          stack.push_back({up, up->links()});
        }
      }
    }
  }

  void orderTopologically() {
    // Kahn's algorithm; among ready nodes the smallest id goes first (deterministic).
    std::map<std::string, int> indegree;
    std::map<std::string, std::vector<std::string>> consumers;
    for (const NodeSpec& n : spec_.nodes) {
      std::set<std::string> ups;
      for (const PortRef* ref : n.links())
        ups.insert(ref->node);
      indegree[n.id] = int(ups.size());
      for (const std::string& u : ups)
        consumers[u].push_back(n.id);
    }
    std::priority_queue<std::string, std::vector<std::string>, std::greater<>> ready;
    for (const auto& [id, d] : indegree)
      if (d == 0) ready.push(id);
    std::vector<NodeSpec> ordered;
    while (!ready.empty()) {
      std::string id = ready.top();
      ready.pop();
      ordered.push_back(*node(id));
      for (const std::string& c : consumers[id])
        if (--indegree[c] == 0) ready.push(c);
    }
    spec_.nodes = std::move(ordered);
  }

  struct Instance {
    std::string file;                        ///< as written in its "file" param
    std::map<std::string, PortRef> outputs;  ///< sub-graph output -> flattened port
  };

  const Registry& registry_;
  IncludeContext& context_;
  GraphSpec spec_;
  std::vector<Diagnostic> diags_;
  /// Errors inside included sub-graphs, each with the place of its Graph node in this file.
  std::vector<std::pair<SourceLoc, Diagnostic>> included_;
  std::map<std::string, Instance> instances_;        ///< Graph nodes by id
  std::map<std::string, std::string> linkPointers_;  ///< SubgraphExpansion::linkPointers
  std::set<std::string> knownIds_;
  std::unordered_map<std::string, std::size_t> byId_;  ///< into spec_.nodes (before ordering)
};

}  // namespace

std::string paramRangeText(const ParamSpec& spec) {
  std::string lo = spec.min ? boundText(spec, *spec.min) : "-inf";
  std::string hi = spec.max ? boundText(spec, *spec.max) : "inf";
  return "[" + lo + ", " + hi + "]";
}

json canonicalParam(const ParamSpec& spec, const json& v, std::string& error) {
  error.clear();
  json out;
  if (v.is_string())  // JSON text is UTF-8; raw bytes can still come from --set or a host
    if (std::size_t bad = invalidUtf8Offset(v.get_ref<const std::string&>());
        bad != std::string::npos) {
      error = "is not valid UTF-8 text (byte " + std::to_string(bad) +
              " of the string; names must be UTF-8)";
      return {};
    }
  switch (spec.kind) {
    case ParamKind::Number: {
      if (!v.is_number()) {
        error = "expects a number, found " + describe(v);
        return {};
      }
      double d = v.get<double>();
      if (!std::isfinite(d)) {
        error = "must be finite, found " + formatNumber(d);
        return {};
      }
      if (!inRange(spec, d)) {
        error = "= " + formatNumber(d) + " is out of range " + paramRangeText(spec);
        return {};
      }
      out = d;
      break;
    }
    case ParamKind::Integer: {
      // integers beyond 64 bits (unsigned ones, or whole doubles past 2^53) are out of
      // range, never wrapped or truncated
      if (v.is_number_unsigned() &&
          v.get<std::uint64_t>() > std::uint64_t(std::numeric_limits<std::int64_t>::max())) {
        error = "= " + v.dump() + " is out of range " + paramRangeText(spec);
        return {};
      }
      if (v.is_number_float() && std::isfinite(v.get<double>()) &&
          std::floor(v.get<double>()) == v.get<double>() && std::fabs(v.get<double>()) >= 9e15) {
        error = "= " + formatNumber(v.get<double>()) + " is out of range " + paramRangeText(spec);
        return {};
      }
      bool integral =
          v.is_number_integer() ||
          (v.is_number_float() && std::isfinite(v.get<double>()) &&
           std::floor(v.get<double>()) == v.get<double>() && std::fabs(v.get<double>()) < 9e15);
      if (!integral) {
        error = "expects an integer, found " + describe(v);
        return {};
      }
      std::int64_t i = v.is_number_integer() ? v.get<std::int64_t>()
                                             : static_cast<std::int64_t>(v.get<double>());
      if (!inRange(spec, double(i))) {
        error = "= " + std::to_string(i) + " is out of range " + paramRangeText(spec);
        return {};
      }
      out = i;
      break;
    }
    case ParamKind::Bool:
      if (!v.is_boolean()) {
        error = "expects true or false, found " + describe(v);
        return {};
      }
      out = v;
      break;
    case ParamKind::String:
    case ParamKind::Path:
      if (!v.is_string()) {
        error = "expects a string, found " + describe(v);
        return {};
      }
      out = v;
      break;
    case ParamKind::Enum: {
      std::string choices;
      for (const std::string& c : spec.choices)
        choices += (choices.empty() ? "'" : ", '") + c + "'";
      if (!v.is_string()) {
        error = "expects one of " + choices + ", found " + describe(v);
        return {};
      }
      const std::string s = v.get<std::string>();
      if (std::find(spec.choices.begin(), spec.choices.end(), s) == spec.choices.end()) {
        error = "= '" + s + "' is not one of " + choices + didYouMean(s, spec.choices);
        return {};
      }
      out = v;
      break;
    }
    case ParamKind::NumberList: {
      if (!v.is_array()) {
        error = "expects an array of numbers, found " + describe(v);
        return {};
      }
      out = json::array();
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (!v[i].is_number() || !std::isfinite(v[i].get<double>())) {
          error =
              "element " + std::to_string(i) + " must be a finite number, found " + describe(v[i]);
          return {};
        }
        if (!inRange(spec, v[i].get<double>())) {
          error = "element " + std::to_string(i) + " = " + v[i].dump() + " is out of range " +
                  paramRangeText(spec);
          return {};
        }
        out.push_back(v[i].get<double>());
      }
      break;
    }
    case ParamKind::Json:
      if (auto at = firstNonFinitePointer(v)) {
        error = "contains a non-finite number" + (at->empty() ? "" : " at " + *at);
        return {};
      }
      out = v;
      break;
  }
  if (spec.check) {
    error = spec.check(out);
    if (!error.empty()) return {};
  }
  return out;
}

std::string resolveGraphPath(const std::string& baseDir, const std::string& path) {
  std::filesystem::path p(path);
  if (p.is_absolute() || baseDir.empty()) return p.lexically_normal().string();
  return (std::filesystem::path(baseDir) / p).lexically_normal().string();
}

std::string pathProblem(const std::string& baseDir, const std::string& path) {
  const std::string resolved = resolveGraphPath(baseDir, path);
  const std::string why = inputFileProblem(resolved);
  if (why.empty()) return "";
  return "names a file that " + why + ": '" + path + "' (looked for " + resolved + ")";
}

std::vector<const PortRef*> NodeSpec::links() const {
  std::vector<const PortRef*> out;
  out.reserve(inputs.size() + paramLinks.size());
  for (const auto& [name, ref] : inputs)
    out.push_back(&ref);
  for (const auto& [name, ref] : paramLinks)
    out.push_back(&ref);
  return out;
}

const NodeSpec* GraphSpec::findNode(std::string_view id) const {
  for (const NodeSpec& n : nodes)
    if (n.id == id) return &n;
  return nullptr;
}

std::string GraphSpec::resolveParamAddress(std::string_view address) const {
  auto it = paramAliases.find(std::string(address));
  return it == paramAliases.end() ? std::string(address) : it->second;
}

std::string GraphSpec::resolvePortAddress(std::string_view port) const {
  auto it = portAliases.find(std::string(port));
  return it == portAliases.end() ? std::string(port) : it->second.str();
}

const LocatedJson& GraphSpec::sourceOf(const NodeSpec& node) const {
  return node.source ? *node.source : source;
}

const std::string& GraphSpec::baseDirOf(const NodeSpec& node) const {
  return node.source ? node.baseDir : baseDir;
}

GraphSpec parseGraphIncluded(std::string_view text, const std::string& fileName,
                             const Registry& registry, IncludeContext& context) {
  return Validator(fileName, registry, parseLocatedJson(text, fileName), context).run();
}

GraphSpec parseGraph(std::string_view text, const std::string& fileName, const Registry& registry) {
  IncludeContext context;
  if (!fileName.empty() && fileName.front() != '<') {
    std::error_code ec;
    std::filesystem::path p = std::filesystem::weakly_canonical(fileName, ec);
    context.chain.push_back(ec ? fileName : p.string());
  }
  return parseGraphIncluded(text, fileName, registry, context);
}

GraphSpec loadGraphFile(const std::string& path, const Registry& registry) {
  std::string text;
  try {
    text = readInputFile(path);
  } catch (const InputFileError& e) {
    throw GraphError(
        {{SourceLoc{path, 0, 0}, "", "", "cannot read the graph file: it " + e.reason()}});
  }
  return parseGraph(text, path, registry);
}

}  // namespace vaultgraph
