# Processing benchmark: the paper's figures and Table 1 rows (docs/reproduction.md).
add_executable(bench_processing main.cpp)
target_link_libraries(bench_processing PRIVATE vaultgraph_geometry vaultgraph_engine)
# the tests' figure set-ups (tests/processing/setups.hpp: Fig. 10)
target_include_directories(bench_processing PRIVATE ${CMAKE_SOURCE_DIR}/tests/processing)
vaultgraph_warnings(bench_processing)
if(VAULTGRAPH_BUILD_TESTS)
  add_test(NAME "bench: bench_processing runs (smoke, fig5 fig8 fit)"
           COMMAND bench_processing fig5 fig8 fit)
endif()
