// The C API (vaultgraph.h) over the C++ embedding API. Every entry point catches every
// exception: nothing C++ crosses the boundary.
#include "vaultgraph.h"

#include <cstdlib>
#include <cstring>
#include <vaultgraph/engine/graph_description.hpp>
#include <vaultgraph/vaultgraph.hpp>

struct vg_graph {
  explicit vg_graph(vaultgraph::Graph g) : graph(std::move(g)), outputs(graph.outputNames()) {}
  vaultgraph::Graph graph;
  std::vector<std::string> outputs;
  std::string error = "";
  std::string errorJson = "[]";
};

namespace {

using vaultgraph::Diagnostic;

char* copyString(const std::string& s) {
  char* p = static_cast<char*>(std::malloc(s.size() + 1));
  if (p) std::memcpy(p, s.c_str(), s.size() + 1);
  return p;
}

void setError(vg_graph* g, const std::vector<Diagnostic>& diagnostics) {
  g->error = vaultgraph::formatDiagnostics(diagnostics);
  nlohmann::json j = nlohmann::json::array();
  for (const Diagnostic& d : diagnostics)
    j.push_back(d.toJson());
  g->errorJson = j.dump();
}

/// Runs `f` with the graph's error state reset; maps exceptions to status codes.
template <class F>
int guarded(vg_graph* g, F&& f) {
  if (!g) return VG_USAGE;
  g->error.clear();
  g->errorJson = "[]";
  try {
    f();
    return VG_OK;
  } catch (const vaultgraph::GraphError& e) {
    setError(g, e.diagnostics());
    return VG_INVALID;
  } catch (const vaultgraph::EvaluationError& e) {
    setError(g, e.diagnostics());
    return VG_NODE_FAILED;
  } catch (const std::exception& e) {
    setError(g, {vaultgraph::makeDiagnostic(e.what())});
    return VG_INVALID;
  } catch (...) {
    setError(g, {vaultgraph::makeDiagnostic("unknown error")});
    return VG_INVALID;
  }
}

vg_graph* wrap(vaultgraph::Graph graph) {
  return new vg_graph(std::move(graph));
}

template <class Load>
vg_graph* loadWith(Load&& load, char** error) {
  try {
    return wrap(load());
  } catch (const vaultgraph::DiagnosticError& e) {
    if (error) *error = copyString(vaultgraph::formatDiagnostics(e.diagnostics()));
  } catch (const std::exception& e) {
    if (error) *error = copyString(e.what());
  }
  return nullptr;
}

}  // namespace

extern "C" {

const char* vg_version(void) {
  static const std::string v = vaultgraph::version();
  return v.c_str();
}

size_t vg_configure_process_memory(void) {
  return vaultgraph::configureProcessMemory().hugePageBytes;
}

vg_graph* vg_load(const char* path, char** error) {
  if (!path) return nullptr;
  return loadWith([&] { return vaultgraph::load(path); }, error);
}

vg_graph* vg_load_string(const char* json, const char* name, char** error) {
  if (!json) return nullptr;
  return loadWith([&] { return vaultgraph::loadString(json, name ? name : "<string>"); }, error);
}

void vg_graph_free(vg_graph* graph) {
  delete graph;
}

int vg_set_param(vg_graph* g, const char* address, const char* json_value) {
  if (!address || !json_value) return VG_USAGE;
  return guarded(g, [&] {
    vaultgraph::LocatedJson v = vaultgraph::parseLocatedJson(json_value, "<value>");
    if (!v.diagnostics.empty()) throw vaultgraph::GraphError(v.diagnostics);
    g->graph.setParam(address, v.value);
  });
}

int vg_evaluate_json(vg_graph* g, const char* output, char** json_out) {
  if (!output || !json_out) return VG_USAGE;
  return guarded(g, [&] { *json_out = copyString(g->graph.evaluate(output)->toJson().dump()); });
}

int vg_evaluate_number(vg_graph* g, const char* output, double* value) {
  if (!output || !value) return VG_USAGE;
  return guarded(g, [&] {
    nlohmann::json j = g->graph.evaluate(output)->toJson();
    if (!j.is_number())
      throw vaultgraph::GraphError(
          {vaultgraph::makeDiagnostic(std::string("output '") + output + "' is not a number")});
    *value = j.get<double>();
  });
}

int vg_metric(vg_graph* g, const char* output, const char* metric, double* value) {
  if (!output || !metric || !value) return VG_USAGE;
  return guarded(g, [&] { *value = vaultgraph::graphMetric(g->graph, output, metric).value; });
}

int vg_describe_json(vg_graph* g, char** json_out) {
  if (!json_out) return VG_USAGE;
  return guarded(g, [&] { *json_out = copyString(vaultgraph::describeGraph(g->graph).dump()); });
}

int vg_export(vg_graph* g, const char* output, const char* extension, char** bytes, size_t* size) {
  if (!output || !extension || !bytes || !size) return VG_USAGE;
  return guarded(g, [&] {
    const vaultgraph::ValuePtr v = g->graph.evaluate(output);  // alive while exports render
    for (vaultgraph::ValueExport& e : v->exports())
      if (e.extension == extension) {
        const std::string data = e.bytes();
        *bytes = static_cast<char*>(std::malloc(data.size() + 1));
        std::memcpy(*bytes, data.data(), data.size());
        (*bytes)[data.size()] = '\0';
        *size = data.size();
        return;
      }
    throw vaultgraph::GraphError({vaultgraph::makeDiagnostic(
        std::string("output '") + output + "' has no ." + extension + " export")});
  });
}

int vg_output_count(const vg_graph* g) {
  return g ? int(g->outputs.size()) : 0;
}

const char* vg_output_name(const vg_graph* g, int index) {
  if (!g || index < 0 || index >= int(g->outputs.size())) return nullptr;
  return g->outputs[std::size_t(index)].c_str();
}

int vg_stats_json(vg_graph* g, char** json_out) {
  if (!json_out) return VG_USAGE;
  return guarded(g, [&] { *json_out = copyString(g->graph.stats().toJson().dump()); });
}

const char* vg_last_error(const vg_graph* g) {
  return g ? g->error.c_str() : "no graph";
}
const char* vg_last_error_json(const vg_graph* g) {
  return g ? g->errorJson.c_str() : "[]";
}

void vg_free(void* pointer) {
  std::free(pointer);
}

}  // extern "C"
