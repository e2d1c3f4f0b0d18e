# cli/: the vaultgraph executable.
add_executable(vaultgraph_cli
  main.cpp
  nodes_command.cpp
  open_url.cpp
  output_files.cpp
  output_formats.cpp
  resident_memory.cpp
  run_command.cpp
  serve_command.cpp
  session_command.cpp
  set_assignment.cpp
  studio_file_guard.cpp
  sweep_command.cpp
  validate_command.cpp
)
set_target_properties(vaultgraph_cli PROPERTIES OUTPUT_NAME vaultgraph
  RUNTIME_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}"
  INSTALL_RPATH "$ORIGIN/../${CMAKE_INSTALL_LIBDIR}")
target_link_libraries(vaultgraph_cli PRIVATE vaultgraph vaultgraph_server CLI11::CLI11 TBB::tbb)
vaultgraph_warnings(vaultgraph_cli)
