/* A C host of vaultgraph: load a graph, read a metric, change a param, read it again, and
 * show how errors come back.
 *
 *   vaultgraph_c_host GRAPH OUTPUT METRIC NODE.PARAM JSON-VALUE */
#include <stdio.h>
#include <vaultgraph.h>

int main(int argc, char** argv) {
  if (argc != 6) {
    fprintf(stderr, "usage: vaultgraph_c_host GRAPH OUTPUT METRIC NODE.PARAM JSON-VALUE\n");
    return 2;
  }
  /* this program owns its process: let malloc keep memory and use huge pages */
  vg_configure_process_memory();
  char* error = NULL;
  vg_graph* g = vg_load(argv[1], &error);
  if (!g) {
    fprintf(stderr, "%s\n", error);
    vg_free(error);
    return 1;
  }
  printf("vaultgraph %s, %d outputs\n", vg_version(), vg_output_count(g));
  double value = 0;
  if (vg_metric(g, argv[2], argv[3], &value) != VG_OK) {
    fprintf(stderr, "%s\n", vg_last_error(g));
    return 3;
  }
  printf("%s:%s = %.6f\n", argv[2], argv[3], value);
  if (vg_set_param(g, argv[4], argv[5]) != VG_OK) {
    fprintf(stderr, "%s\n", vg_last_error(g));
    return 1;
  }
  vg_metric(g, argv[2], argv[3], &value);
  printf("after %s = %s: %s:%s = %.6f\n", argv[4], argv[5], argv[2], argv[3], value);
  /* errors are values, not crashes */
  int status = vg_set_param(g, "nope.param", "1");
  printf("bad param: status %d, %s\n", status, vg_last_error(g));
  char* stats = NULL;
  vg_stats_json(g, &stats);
  printf("stats: %s\n", stats);
  vg_free(stats);
  vg_graph_free(g);
  return 0;
}
