# server/: the studio server of `vaultgraph serve` (HTTP + WebSocket on Boost.Beast, header-only),
# used by cli/ only.
find_package(Threads REQUIRED)
add_library(vaultgraph_server STATIC
  array_digest.cpp
  array_message.cpp
  graph_description.cpp
  static_files.cpp
  studio_server.cpp
)
target_include_directories(vaultgraph_server PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(vaultgraph_server PUBLIC vaultgraph PRIVATE Threads::Threads)
vaultgraph_warnings(vaultgraph_server)
