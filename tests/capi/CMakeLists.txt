# The C API (bindings/c/vaultgraph.h) against the shared library: describe, metric, errors.
add_executable(capi_tests capi_test.cpp)
target_link_libraries(capi_tests PRIVATE vaultgraph Catch2::Catch2)
target_compile_definitions(capi_tests PRIVATE VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
vaultgraph_warnings(capi_tests)
catch_discover_tests(capi_tests TEST_PREFIX "capi: " EXTRA_ARGS --warn NoTests)
