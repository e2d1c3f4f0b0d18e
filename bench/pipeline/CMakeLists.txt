# Pipeline benchmark: PointSet -> Weights -> RegularTriangulate -> PowerDual -> ForceDensity ->
# HeightSolve on jittered grids, with bare CGAL and bare Eigen baselines in the same binary.
add_executable(bench_pipeline main.cpp)
target_link_libraries(bench_pipeline PRIVATE vaultgraph_geometry vaultgraph_engine)
vaultgraph_warnings(bench_pipeline)
if(VAULTGRAPH_BUILD_TESTS)
  add_test(NAME "bench: bench_pipeline runs (smoke, 1000 points)" COMMAND bench_pipeline 1000)
endif()
