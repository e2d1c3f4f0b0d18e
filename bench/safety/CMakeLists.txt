# Thrust-in-envelope benchmark (issue 15): dome min_thickness / best_fit at given sizes.
add_executable(bench_safety main.cpp)
target_link_libraries(bench_safety PRIVATE vaultgraph_geometry)
# the ring triangulations of the dome are the tests' fixture
target_include_directories(bench_safety PRIVATE ${CMAKE_SOURCE_DIR}/tests/assessment)
vaultgraph_warnings(bench_safety)
if(VAULTGRAPH_BUILD_TESTS)
  add_test(NAME "bench: bench_safety runs (smoke, 61 vertices)" COMMAND bench_safety 4)
endif()
