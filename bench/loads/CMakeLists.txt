# Target-rise benchmark: self-weight + target rise against one plain HeightSolve (issue 13).
add_executable(bench_loads main.cpp)
target_link_libraries(bench_loads PRIVATE vaultgraph_geometry vaultgraph_engine)
vaultgraph_warnings(bench_loads)
if(VAULTGRAPH_BUILD_TESTS)
  add_test(NAME "bench: bench_loads runs (smoke, 1000 points)" COMMAND bench_loads --repeats 1 1000)
endif()
