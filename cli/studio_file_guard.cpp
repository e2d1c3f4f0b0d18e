// `vaultgraph serve`: a `set` of a Path param over the WebSocket is refused (whoever reaches
// the page could otherwise make the server read any file it can), unless it sets the value
// the graph file already gives. The graph file is edited to read another file (live reload).
#include "studio_file_guard.hpp"

#include <nlohmann/json.hpp>

#include "vaultgraph/engine/graph_description.hpp"

namespace vaultgraph::cli {

using nlohmann::json;

std::optional<std::string> refusedByStudio(const Graph& graph, const std::string& line) {
  const json request = json::parse(line, nullptr, /*allow_exceptions=*/false);
  if (!request.is_object() || request.value("op", json()) != "set") return std::nullopt;
  const json address = request.value("param", json()), value = request.value("value", json());
  if (!address.is_string()) return std::nullopt;
  const json description = describeGraph(graph);
  for (const char* list : {"params", "inputs"})
    for (const json& p : description.value(list, json::array())) {
      if (p.value("address", "") != address || p.value("kind", "") != "path") continue;
      if (value == p.value("value", json())) return std::nullopt;
      const std::string node = p.value("node", ""), name = p.value("param", "");
      const Diagnostic d =
          makeDiagnostic("param '" + name +
                             "' is a file path: the studio reads only the graph file and the files "
                             "it names (edit the graph file to name another)",
                         node, "/nodes/" + node + "/params/" + name);
      json reply = {{"ok", false}, {"error", json::array({d.toJson()})}};
      reply["id"] = request.value("id", json());
      return reply.dump();
    }
  return std::nullopt;
}

}  // namespace vaultgraph::cli
