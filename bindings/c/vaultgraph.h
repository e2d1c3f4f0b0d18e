/* The vaultgraph C API: load a graph, set params, evaluate outputs, read statistics.
 * For hosts in C, C#, Rust, Julia, Grasshopper (P/Invoke) ...: opaque handles, plain C
 * types only, errors as return codes with the text available from the handle.
 *
 *   char* err = NULL;
 *   vg_graph* g = vg_load("graphs/dome.json", &err);
 *   if (!g) { fprintf(stderr, "%s\n", err); vg_free(err); return 1; }
 *   vg_set_param(g, "hs.loads", "{\"per_power_cell_area\": 2}");
 *   double rise;
 *   if (vg_metric(g, "hs.network", "rise", &rise) != VG_OK) puts(vg_last_error(g));
 *   vg_graph_free(g);
 *
 * Strings returned through char** are allocated by the library: release them with vg_free.
 * A handle is used by one thread at a time. See docs/c-api.md. */
#ifndef VAULTGRAPH_H
#define VAULTGRAPH_H

#include <stddef.h>

#ifdef __cplusplus
extern "C" {
#endif

typedef struct vg_graph vg_graph;

enum vg_status {
  VG_OK = 0,
  VG_INVALID = 1,     /* invalid graph, param, name or value */
  VG_USAGE = 2,       /* a NULL argument or the like */
  VG_NODE_FAILED = 3  /* a node failed while evaluating */
};

/* "MAJOR.MINOR.PATCH"; static storage. */
const char* vg_version(void);

/* Process-wide memory settings for hosts that own their process: glibc malloc keeps freed
 * memory and the heap uses transparent huge pages (far fewer page faults on large graphs).
 * Call once, early, before threads start; it changes malloc for the whole process. Returns
 * the number of heap bytes advised to use huge pages (0 when unavailable). */
size_t vg_configure_process_memory(void);

/* Loads and validates a graph file (or JSON text; `name` is used in messages). On failure
 * returns NULL and, when `error` is not NULL, stores every diagnostic (one per line) in
 * *error, to be released with vg_free. */
vg_graph* vg_load(const char* path, char** error);
vg_graph* vg_load_string(const char* json, const char* name, char** error);
void vg_graph_free(vg_graph* graph);

/* Sets "node.param" to a JSON value ("2", "\"grid\"", "[1, 2]", "null" = default). */
int vg_set_param(vg_graph* graph, const char* address, const char* json_value);

/* Evaluates a graph output or "node.port" and stores its JSON text in *json_out. */
int vg_evaluate_json(vg_graph* graph, const char* output, char** json_out);
/* Evaluates a Number or Integer output. */
int vg_evaluate_number(vg_graph* graph, const char* output, double* value);
/* A metric that the producing node publishes (see the node reference), e.g.
 * vg_metric(g, "hs.network", "rise", &x). */
int vg_metric(vg_graph* graph, const char* output, const char* metric, double* value);
/* Every settable param and the graph outputs, as JSON (what a UI builds its controls from):
 * {"params": [{"address", "node", "type", "param", "kind", "value", "default", "min", "max",
 *              "choices", "doc", "required", "value_node"}], "outputs": [{"name", "port",
 * "type"}]}; see docs/session-protocol.md ("describe"). */
int vg_describe_json(vg_graph* graph, char** json_out);
/* Another file format of an output ("obj", "ply", "svg"): bytes and size. */
int vg_export(vg_graph* graph, const char* output, const char* extension, char** bytes,
              size_t* size);

/* Graph outputs: their number and the i-th name (valid while the graph lives). */
int vg_output_count(const vg_graph* graph);
const char* vg_output_name(const vg_graph* graph, int index);

/* Per-node statistics as JSON: {"nodes": {"ID": {"evaluations", "cache_hits", ...}}, ...}. */
int vg_stats_json(vg_graph* graph, char** json_out);

/* The diagnostics of the last failed call on `graph`, formatted (one per line) or as a JSON
 * list of {message, file, line, col, node, pointer}; "" / "[]" when it succeeded. Valid
 * until the next call on the graph. */
const char* vg_last_error(const vg_graph* graph);
const char* vg_last_error_json(const vg_graph* graph);

void vg_free(void* pointer);

#ifdef __cplusplus
}
#endif

#endif /* VAULTGRAPH_H */
