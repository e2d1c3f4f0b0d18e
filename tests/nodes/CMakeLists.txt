# Node tests: the built-in nodes through graphs, against the public library.
add_executable(nodes_tests envelope_node_test.cpp input_files_test.cpp interop_test.cpp loads_test.cpp main.cpp
  nodes_test.cpp param_hardening_test.cpp plan_nodes_test.cpp progress_test.cpp round_off_tension_test.cpp
  slider_moves_test.cpp svg_pictures_test.cpp thrust_in_envelope_node_test.cpp units_test.cpp
  value_nodes_test.cpp)
target_link_libraries(nodes_tests PRIVATE vaultgraph Catch2::Catch2)
target_compile_definitions(nodes_tests PRIVATE VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VAULTGRAPH_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}")
vaultgraph_warnings(nodes_tests)
catch_discover_tests(nodes_tests TEST_PREFIX "nodes: " EXTRA_ARGS --warn NoTests)
