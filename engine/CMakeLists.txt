# engine/: the dataflow runtime. Knows nothing of geometry; depends on nlohmann-json,
# xxhash and (for parallel sweeps) oneTBB.
add_library(vaultgraph_engine OBJECT
  src/cache.cpp
  src/diagnostic.cpp
  src/graph.cpp
  src/graph_description.cpp
  src/graph_spec.cpp
  src/subgraph.cpp
  src/hash.cpp
  src/thread_heap.cpp
  src/input_file.cpp
  src/json_data.cpp
  src/json_source.cpp
  src/json_text.cpp
  src/node_reference.cpp
  src/node_type.cpp
  src/param_link.cpp
  src/process_memory.cpp
  src/registry.cpp
  src/sweep.cpp
  src/sweep_table.cpp
  src/value.cpp
)
target_include_directories(vaultgraph_engine PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
target_link_libraries(vaultgraph_engine PUBLIC nlohmann_json::nlohmann_json
                                        PRIVATE vaultgraph_xxhash TBB::tbb)
vaultgraph_warnings(vaultgraph_engine)
