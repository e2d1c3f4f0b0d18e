// `vaultgraph session GRAPH`: one live graph driven by JSON lines on stdin/stdout, so that
// hosts in any language can embed the engine (docs/session-protocol.md). One request per
// line; one reply per request, carrying the request's "id" and "ok". A bad request gets an
// error reply and the session goes on; end of input or {"op":"quit"} ends it.
#include <cmath>
#include <iostream>
#include <string>

#include "commands.hpp"
#include "diagnostics_output.hpp"
#include "session_line.hpp"
#include "set_assignment.hpp"
#include "vaultgraph/engine/graph_description.hpp"

namespace vaultgraph::cli {

namespace {

using nlohmann::json;

struct RequestError {
  std::vector<Diagnostic> diagnostics;
};

[[noreturn]] void badRequest(const std::string& message) {
  throw RequestError{{Diagnostic{{}, "", "", message}}};
}

const json& field(const json& request, const char* name, json::value_t type, const char* what) {
  auto it = request.find(name);
  if (it == request.end()) badRequest(std::string("missing \"") + name + "\" (" + what + ")");
  bool ok = type == json::value_t::string ? it->is_string() : true;
  if (!ok) badRequest(std::string("\"") + name + "\" must be " + what);
  return *it;
}

json errorJson(const std::vector<Diagnostic>& diagnostics) {
  json e = json::array();
  for (const Diagnostic& d : diagnostics)
    e.push_back(d.toJson());
  return e;
}

class Session {
 public:
  explicit Session(Graph& graph) : graph_(graph) {}

  /// Handles one request line; returns false when the session should end.
  bool handle(const std::string& line, json& reply) {
    reply = json::object();
    reply["id"] = nullptr;
    LocatedJson parsed = parseLocatedJson(line, "<request>");
    try {
      if (!parsed.diagnostics.empty()) throw RequestError{parsed.diagnostics};
      const json& request = parsed.value;
      if (!request.is_object()) badRequest("a request must be a JSON object");
      if (request.contains("id")) reply["id"] = request["id"];
      const std::string op =
          field(request, "op", json::value_t::string, "a string").get<std::string>();
      reply["ok"] = true;
      if (op == "get") {
        const std::string name =
            field(request, "output", json::value_t::string, "an output name or node.port")
                .get<std::string>();
        ValuePtr v = graph_.evaluate(name);
        reply["type"] = std::string(v->typeName());
        reply["value"] = v->toJson();
      } else if (op == "set") {
        const std::string param =
            field(request, "param", json::value_t::string, "a string node.param")
                .get<std::string>();
        if (!request.contains("value")) badRequest("missing \"value\"");
        graph_.setParam(param, request["value"]);
      } else if (op == "param") {
        const std::string param =
            field(request, "param", json::value_t::string, "a string node.param")
                .get<std::string>();
        reply["value"] = graph_.param(param);
      } else if (op == "metric") {
        const std::string output =
            field(request, "output", json::value_t::string, "an output name or node.port")
                .get<std::string>();
        const std::string metric =
            field(request, "metric", json::value_t::string, "a metric name").get<std::string>();
        const MetricValue m = graphMetric(graph_, output, metric);
        reply["value"] = m.integer ? json(std::llround(m.value)) : json(m.value);
      } else if (op == "describe") {
        reply["value"] = describeGraph(graph_);
      } else if (op == "outputs") {
        reply["value"] = graph_.outputNames();
      } else if (op == "stats") {
        reply["value"] = graph_.stats().toJson();
      } else if (op == "reload") {
        graph_.reload();
      } else if (op == "quit") {
        return false;
      } else {
        badRequest("unknown op '" + op + "'" +
                   didYouMean(op, {"get", "set", "param", "metric", "describe", "outputs", "stats",
                                   "reload", "quit"}));
      }
    } catch (const RequestError& e) {
      fail(reply, e.diagnostics);
    } catch (const DiagnosticError& e) {
      fail(reply, e.diagnostics());
    } catch (const std::exception& e) {
      fail(reply, {Diagnostic{{}, "", "", e.what()}});
    }
    return true;
  }

 private:
  static void fail(json& reply, const std::vector<Diagnostic>& diagnostics) {
    reply.erase("value");
    reply.erase("type");
    reply["ok"] = false;
    reply["error"] = errorJson(diagnostics);
  }
  Graph& graph_;
};

}  // namespace

std::string handleSessionLine(Graph& graph, const std::string& line, bool& more) {
  json reply;
  more = Session(graph).handle(line, reply);
  // bytes that are not UTF-8 (say, in a message quoting a file name) become U+FFFD: the
  // reply is always sent and the session goes on
  return reply.dump(-1, ' ', false, json::error_handler_t::replace);
}

int sessionCommand(const std::string& path) {
  std::optional<Graph> graph;
  try {
    graph.emplace(load(path));
  } catch (const GraphError& e) {
    printDiagnostics(e.diagnostics());
    return kInvalid;
  }
  std::string line;
  while (std::getline(std::cin, line)) {
    if (line.find_first_not_of(" \t\r") == std::string::npos) continue;
    bool more = true;
    std::cout << handleSessionLine(*graph, line, more) << '\n' << std::flush;
    if (!more) break;
  }
  return kOk;
}

}  // namespace vaultgraph::cli
