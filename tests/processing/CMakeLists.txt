# Tests of the geometry-processing library (paper Sec. 3.4, 4.2, 4.3, 5). Catch2 v2.
add_executable(processing_tests
  main.cpp
  test_cimc.cpp
  test_odt.cpp
  test_qp.cpp
  test_fit_weights.cpp
  test_up_looking_ldlt.cpp
)
target_link_libraries(processing_tests PRIVATE vaultgraph_geometry Catch2::Catch2)
vaultgraph_warnings(processing_tests)
catch_discover_tests(processing_tests TEST_PREFIX "processing: " EXTRA_ARGS --warn NoTests)

# The processing nodes through graphs, against the public library.
add_executable(processing_graphs_tests main.cpp graphs_test.cpp)
target_link_libraries(processing_graphs_tests PRIVATE vaultgraph Catch2::Catch2)
target_compile_definitions(processing_graphs_tests PRIVATE VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")
vaultgraph_warnings(processing_graphs_tests)
catch_discover_tests(processing_graphs_tests TEST_PREFIX "processing: " EXTRA_ARGS --warn NoTests)

# QPEdit against Ipopt (Debian 12: coinor-libipopt-dev 3.11, header in coin/; Ipopt >= 3.14
# installs it in coin-or/), when present and its C interface compiles as the test uses it.
option(VAULTGRAPH_IPOPT_TEST "build the QPEdit-vs-Ipopt test when Ipopt is found" ON)
if(VAULTGRAPH_IPOPT_TEST)
  find_path(IPOPT_C_INCLUDE_DIR IpStdCInterface.h PATH_SUFFIXES coin coin-or)
  find_library(IPOPT_LIBRARY ipopt)
endif()
if(VAULTGRAPH_IPOPT_TEST AND IPOPT_C_INCLUDE_DIR AND IPOPT_LIBRARY)
  include(CheckCXXSourceCompiles)
  unset(VAULTGRAPH_IPOPT_C_INTERFACE CACHE)  # re-checked on every configure (cheap)
  set(CMAKE_REQUIRED_INCLUDES ${IPOPT_C_INCLUDE_DIR})
  set(CMAKE_REQUIRED_LIBRARIES ${IPOPT_LIBRARY})
  check_cxx_source_compiles("
    #include <IpStdCInterface.h>
    int main() {
      Bool b = TRUE;
      IpoptProblem p = nullptr;
      if (b) FreeIpoptProblem(p);
      return 0;
    }" VAULTGRAPH_IPOPT_C_INTERFACE)
  unset(CMAKE_REQUIRED_INCLUDES)
  unset(CMAKE_REQUIRED_LIBRARIES)
endif()
if(VAULTGRAPH_IPOPT_TEST AND VAULTGRAPH_IPOPT_C_INTERFACE)
  add_executable(processing_ipopt_tests main.cpp test_qp_ipopt.cpp)
  target_include_directories(processing_ipopt_tests PRIVATE ${IPOPT_C_INCLUDE_DIR})
  target_link_libraries(processing_ipopt_tests PRIVATE vaultgraph_geometry Catch2::Catch2
                        ${IPOPT_LIBRARY})
  vaultgraph_warnings(processing_ipopt_tests)
  catch_discover_tests(processing_ipopt_tests TEST_PREFIX "processing: " EXTRA_ARGS --warn NoTests)
else()
  message(STATUS "Ipopt (C interface) not found: the QPEdit-vs-Ipopt test is not built")
endif()
