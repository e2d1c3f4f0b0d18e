# Tests of the geometry-processing library (paper Sec. 3.4, 4.2, 4.3, 5). Catch2 v2.
add_executable(processing_tests
  main.cpp
  test_cimc.cpp
  test_odt.cpp
  test_qp.cpp
  test_fit_weights.cpp
)
target_link_libraries(processing_tests PRIVATE vaultgraph_geometry Catch2::Catch2)
vaultgraph_warnings(processing_tests)
catch_discover_tests(processing_tests TEST_PREFIX "processing: ")

# The processing nodes through graphs, against the public library.
add_executable(processing_graphs_tests main.cpp graphs_test.cpp)
target_link_libraries(processing_graphs_tests PRIVATE vaultgraph Catch2::Catch2)
target_compile_definitions(processing_graphs_tests PRIVATE VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
vaultgraph_warnings(processing_graphs_tests)
catch_discover_tests(processing_graphs_tests TEST_PREFIX "processing: ")

# QPEdit against Ipopt (Debian coinor-libipopt-dev), when present.
find_path(IPOPT_INCLUDE_DIR coin/IpStdCInterface.h)
find_library(IPOPT_LIBRARY ipopt)
if(IPOPT_INCLUDE_DIR AND IPOPT_LIBRARY)
  add_executable(processing_ipopt_tests main.cpp test_qp_ipopt.cpp)
  target_include_directories(processing_ipopt_tests PRIVATE ${IPOPT_INCLUDE_DIR})
  target_link_libraries(processing_ipopt_tests PRIVATE vaultgraph_geometry Catch2::Catch2
                        ${IPOPT_LIBRARY})
  vaultgraph_warnings(processing_ipopt_tests)
  catch_discover_tests(processing_ipopt_tests TEST_PREFIX "processing: ")
else()
  message(STATUS "Ipopt not found: the QPEdit-vs-Ipopt test is not built")
endif()
