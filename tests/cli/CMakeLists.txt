# CLI tests: the real vaultgraph binary, run as a child process.
add_executable(cli_tests cli_test.cpp cli_hardening_test.cpp input_files_test.cpp main.cpp process.cpp
  session_test.cpp sweep_cli_test.cpp)
target_link_libraries(cli_tests PRIVATE nlohmann_json::nlohmann_json Catch2::Catch2)
target_compile_definitions(cli_tests PRIVATE
  VAULTGRAPH_CLI="$<TARGET_FILE:vaultgraph_cli>"
  VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
add_dependencies(cli_tests vaultgraph_cli)
vaultgraph_warnings(cli_tests)
catch_discover_tests(cli_tests TEST_PREFIX "cli: " EXTRA_ARGS --warn NoTests)
