// Flattening a Graph node into the nodes of its sub-graph (see subgraph.hpp).
#include "subgraph.hpp"

#include <algorithm>
#include <filesystem>

#include "vaultgraph/engine/input_file.hpp"

namespace vaultgraph {

namespace {

using nlohmann::json;

std::string canonicalPath(const std::string& path) {
  std::error_code ec;
  std::filesystem::path p = std::filesystem::weakly_canonical(path, ec);
  return ec ? path : p.string();
}

/// "included from FILE:LINE:COL [node 'ID']": where the outer file instances the sub-graph.
std::string includedFrom(const GraphSpec& outer, const std::string& pointer,
                         const std::string& id) {
  const SourceLoc at = outer.source.locate(pointer);
  return "included from " + at.file + ":" + std::to_string(at.line) + ":" + std::to_string(at.col) +
         " [node '" + id + "']";
}

/// Adds the outer "included from" to a note or message: the innermost file comes first, as
/// a compiler lists "In file included from" lines.
std::string withIncludedFrom(const std::string& text, const std::string& from) {
  static const std::string kStart = "(in graph ";
  if (text.find(kStart) == std::string::npos) return text + " (in graph " + from + ")";
  return text.substr(0, text.size() - 1) + ", " + from + ")";
}

/// The sub-graph's name in diagnostics: beside the outer file's name as that was given
/// ("graphs/lib/core.json" for "graphs/vault.json"), not an absolute path.
std::string shownName(const GraphSpec& outer, const std::string& file) {
  std::filesystem::path p(file);
  if (p.is_absolute() || outer.file.empty() || outer.file.front() == '<') return file;
  return (std::filesystem::path(outer.file).parent_path() / p).lexically_normal().string();
}

std::vector<std::string> inputNames(const GraphSpec& sub) {
  std::vector<std::string> names;
  for (const auto& [name, input] : sub.inputs)
    names.push_back(name);
  return names;
}

}  // namespace

SubgraphExpansion expandSubgraph(const std::string& id, const json& node,
                                 const std::string& pointer, const GraphSpec& outer,
                                 const Registry& registry, IncludeContext& context) {
  SubgraphExpansion out;
  auto error = [&](const std::string& at, const std::string& message) {
    out.errors.push_back({outer.source.locate(at), at, id, message});
  };
  const json params = node.contains("params") ? node["params"] : json::object();
  const std::string filePointer = pointer + "/params/file";
  if (!params.is_object() || !params.contains("file") || !params["file"].is_string()) {
    error(params.is_object() && params.contains("file") ? filePointer : pointer,
          "a Graph node needs param 'file': the sub-graph's file, relative to this file's "
          "folder");
    return out;
  }
  const std::string file = params["file"].get<std::string>();
  const std::string resolved = resolveGraphPath(outer.baseDir, file);
  auto known = context.canonicalOf.find(resolved);
  if (known == context.canonicalOf.end()) {
    if (std::string why = pathProblem(outer.baseDir, file); !why.empty()) {
      error(filePointer, "param 'file' " + why);
      return out;
    }
    known = context.canonicalOf.emplace(resolved, canonicalPath(resolved)).first;
  }
  const std::string canonical = known->second;
  // A file that includes itself, directly or through others, is an error, not a recursion.
  auto loop = std::find(context.chain.begin(), context.chain.end(), canonical);
  if (loop != context.chain.end()) {
    std::string path;
    for (auto it = loop; it != context.chain.end(); ++it)
      path += std::filesystem::path(*it).filename().string() + " -> ";
    error(filePointer, "graph '" + file + "' includes itself: " + path +
                           std::filesystem::path(canonical).filename().string());
    return out;
  }
  const std::string from = includedFrom(outer, pointer, id);
  std::shared_ptr<const GraphSpec> sub;
  if (auto it = context.parsed.find(canonical); it != context.parsed.end()) {
    sub = it->second;
  } else {
    context.chain.push_back(canonical);
    try {
      sub = std::make_shared<const GraphSpec>(
          parseGraphIncluded(readInputFile(resolved), shownName(outer, file), registry, context));
    } catch (const InputFileError& e) {
      error(filePointer, "param 'file': cannot read the sub-graph: it " + e.reason());
    } catch (const GraphError& e) {
      for (Diagnostic d : e.diagnostics()) {  // located in the sub-graph's file
        d.message = withIncludedFrom(d.message, from);
        if (!d.node.empty()) d.node = id + "/" + d.node;
        out.errors.push_back(std::move(d));
      }
    }
    context.chain.pop_back();
    if (!sub) return out;
    context.parsed[canonical] = sub;
  }

  // The sub-graph's nodes, renamed into the instance's namespace.
  const std::shared_ptr<const LocatedJson> subSource(sub, &sub->source);
  const std::string prefix = id + "/";
  for (NodeSpec n : sub->nodes) {
    n.id = prefix + n.id;
    for (auto& [input, ref] : n.inputs)
      ref.node = prefix + ref.node;
    for (auto& [param, ref] : n.paramLinks)
      ref.node = prefix + ref.node;
    if (!n.source) {
      n.source = subSource;
      n.baseDir = sub->baseDir;
      n.includedFrom = "(in graph " + from + ")";
    } else {
      n.includedFrom = withIncludedFrom(n.includedFrom, from);
    }
    out.nodes.push_back(std::move(n));
  }
  for (const auto& [name, ref] : sub->outputs)
    out.outputs[name] = {prefix + ref.node, ref.port};
  for (const auto& [name, input] : sub->inputs)
    out.paramAliases[id + "." + name] = prefix + input.param;
  for (const auto& [alias, target] : sub->paramAliases)
    out.paramAliases[prefix + alias] = prefix + target;

  // Inputs given a value by the instance: "params": {"span": 10}.
  for (auto it = params.begin(); it != params.end(); ++it) {
    if (it.key() == "file") continue;
    const std::string at = appendPointer(pointer + "/params", it.key());
    auto input = sub->inputs.find(it.key());
    if (input == sub->inputs.end()) {
      error(at, "unknown input '" + it.key() + "' of graph '" + file + "'" +
                    didYouMean(it.key(), inputNames(*sub)));
      continue;
    }
    const std::string& address = input->second.param;
    const std::string nodeId = prefix + address.substr(0, address.find('.'));
    auto target = std::find_if(out.nodes.begin(), out.nodes.end(),
                               [&](const NodeSpec& n) { return n.id == nodeId; });
    const ParamSpec* spec = target->type->findParam(address.substr(address.find('.') + 1));
    std::string why;
    json value = canonicalParam(*spec, it.value(), why);
    if (why.empty() && spec->kind == ParamKind::Path)
      why = pathProblem(target->baseDir, value.get<std::string>());
    if (why.empty()) {
      json withValue = target->params;
      withValue[spec->name] = value;
      why = unusedParamMessage(*spec, withValue);
    }
    if (!why.empty())
      error(at,
            "input '" + it.key() + "' (param '" + address + "' of graph '" + file + "') " + why);
    else
      target->params[spec->name] = std::move(value);
  }
  // Inputs linked to outer outputs: "inputs": {"span": "s.value"}.
  if (node.contains("inputs") && node["inputs"].is_object())
    for (auto it = node["inputs"].begin(); it != node["inputs"].end(); ++it) {
      const std::string at = appendPointer(pointer + "/inputs", it.key());
      if (!sub->inputs.count(it.key())) {
        error(at, "unknown input '" + it.key() + "' of graph '" + file + "'" +
                      didYouMean(it.key(), inputNames(*sub)));
        continue;
      }
      const std::string link = it.value().is_string() ? it.value().get<std::string>() : "";
      const auto dot = link.find('.');
      if (dot == std::string::npos || dot == 0 || dot + 1 == link.size() ||
          link.find('.', dot + 1) != std::string::npos) {
        error(at,
              "input '" + it.key() + "' must be a link \"node.port\", found " + it.value().dump());
        continue;
      }
      if (params.contains(it.key())) {
        error(at, "input '" + it.key() +
                      "' is both given in \"params\" and linked in \"inputs\": keep one");
        continue;
      }
      // The sub-graph's param is driven by the link (a param link of the flattened node).
      const std::string& address = sub->inputs.at(it.key()).param;
      const std::string nodeId = prefix + address.substr(0, address.find('.'));
      const std::string param = address.substr(address.find('.') + 1);
      auto target = std::find_if(out.nodes.begin(), out.nodes.end(),
                                 [&](const NodeSpec& n) { return n.id == nodeId; });
      target->params.erase(param);
      target->paramLinks[param] = {link.substr(0, dot), link.substr(dot + 1)};
      out.linkPointers[nodeId + "." + param] = at;
    }
  else if (node.contains("inputs"))
    error(pointer + "/inputs", "\"inputs\" must be an object");
  return out;
}

}  // namespace vaultgraph
