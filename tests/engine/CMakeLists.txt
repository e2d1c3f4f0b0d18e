# Engine tests: the runtime with test-only node types (no geometry, no built-in nodes).
add_executable(engine_tests
  evaluation_test.cpp
  hardening_test.cpp
  main.cpp
  test_nodes.cpp
  param_link_test.cpp
  subgraph_test.cpp
  sweep_test.cpp
  validation_test.cpp
)
target_link_libraries(engine_tests PRIVATE vaultgraph_engine Catch2::Catch2)
target_compile_definitions(engine_tests PRIVATE
  VAULTGRAPH_TEST_DATA="${CMAKE_SOURCE_DIR}/tests/data")
vaultgraph_warnings(engine_tests)
catch_discover_tests(engine_tests TEST_PREFIX "engine: " EXTRA_ARGS --warn NoTests)

# Process-wide malloc settings change the whole process: their own executable.
add_executable(process_memory_tests main.cpp process_memory_test.cpp)
target_link_libraries(process_memory_tests PRIVATE vaultgraph_engine Catch2::Catch2)
vaultgraph_warnings(process_memory_tests)
catch_discover_tests(process_memory_tests TEST_PREFIX "engine: " EXTRA_ARGS --warn NoTests)
