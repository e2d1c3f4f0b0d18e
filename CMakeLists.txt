# vaultgraph: a node-graph engine for self-supporting masonry surfaces.
# Layers (see docs/architecture.md): engine <- nodes/geometry <- nodes <- cli.
cmake_minimum_required(VERSION 3.25)
project(vaultgraph VERSION 0.1.0 LANGUAGES CXX)

if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()
set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)

find_program(CCACHE_PROGRAM ccache)
if(CCACHE_PROGRAM)
  set(CMAKE_CXX_COMPILER_LAUNCHER "${CCACHE_PROGRAM}")
endif()

option(VAULTGRAPH_BUILD_TESTS "Build the test suite" ON)
option(VAULTGRAPH_BUILD_BENCH "Build the benchmarks" ON)
set(VAULTGRAPH_PYTHON "/usr/bin/python3" CACHE FILEPATH
    "Debian's python3 (its packages, e.g. python3-jsonschema, are used by tests)")

# Project code: warnings are errors. Third-party headers are included as SYSTEM.
function(vaultgraph_warnings target)
  target_compile_options(${target} PRIVATE -Wall -Wextra -Werror)
  # GCC 12 reports false "maybe-uninitialized" positives for std::string members of
  # brace-initialised aggregates (GCC bugs 105562, 107919); switch that one off.
  if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU")
    target_compile_options(${target} PRIVATE -Wno-maybe-uninitialized)
  endif()
  # clang (the fuzz build) does not know that GCC warning, which two files silence by pragma
  if(CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    target_compile_options(${target} PRIVATE -Wno-unknown-warning-option)
  endif()
endfunction()

# libFuzzer harnesses (fuzz/README.md): every target is instrumented for coverage and checked
# by ASan + UBSan, so this is a build folder of its own (`make fuzz` uses build-fuzz/).
option(VAULTGRAPH_FUZZ "Build the libFuzzer harnesses in fuzz/ (clang only)" OFF)
if(VAULTGRAPH_FUZZ)
  if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
    message(FATAL_ERROR "VAULTGRAPH_FUZZ needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++")
  endif()
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=all
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# Dependencies. Find the CONFIG packages *before* CGAL: CGAL's find modules shadow them.
find_package(nlohmann_json 3.10 CONFIG REQUIRED)
find_package(Eigen3 3.3 CONFIG REQUIRED)
find_package(OpenMesh CONFIG REQUIRED)  # targets OpenMeshCore / OpenMeshTools, no version file
find_package(TBB CONFIG REQUIRED)
find_package(muparser CONFIG REQUIRED)
find_package(CLI11 CONFIG REQUIRED)
find_package(CGAL CONFIG REQUIRED)

find_path(XXHASH_INCLUDE_DIR xxhash.h REQUIRED)
find_library(XXHASH_LIBRARY NAMES xxhash REQUIRED)
add_library(vaultgraph_xxhash INTERFACE)
target_include_directories(vaultgraph_xxhash SYSTEM INTERFACE ${XXHASH_INCLUDE_DIR})
target_link_libraries(vaultgraph_xxhash INTERFACE ${XXHASH_LIBRARY})

include(GNUInstallDirs)

add_subdirectory(engine)          # vaultgraph_engine (OBJECT): the dataflow runtime
add_subdirectory(nodes/geometry)  # vaultgraph_geometry (OBJECT): the plain geometry library
add_subdirectory(nodes)           # vaultgraph_nodes (OBJECT): node types over the geometry

# The product library a host links: engine + geometry + nodes in one shared object.
# Its dependencies on CGAL/OpenMesh/Eigen stay private; the public headers need nlohmann_json.
add_library(vaultgraph SHARED bindings/c/vaultgraph_c.cpp)
add_library(vaultgraph::vaultgraph ALIAS vaultgraph)
target_link_libraries(vaultgraph
  PUBLIC nlohmann_json::nlohmann_json
  PRIVATE vaultgraph_engine vaultgraph_geometry vaultgraph_nodes)
target_include_directories(vaultgraph PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/engine/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/nodes/include>
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/bindings/c>
  $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
set_target_properties(vaultgraph PROPERTIES
  VERSION ${PROJECT_VERSION} SOVERSION ${PROJECT_VERSION_MAJOR}
  BUILD_RPATH "${CMAKE_BINARY_DIR}"
  LIBRARY_OUTPUT_DIRECTORY "${CMAKE_BINARY_DIR}")

vaultgraph_warnings(vaultgraph)
add_subdirectory(server)          # vaultgraph_server (STATIC): HTTP + WebSocket of `serve`
add_subdirectory(web web-build)            # the studio page, copied into build/web
add_subdirectory(cli)
option(VAULTGRAPH_BUILD_PYTHON "Build the Python module" ON)
if(VAULTGRAPH_BUILD_PYTHON)
  add_subdirectory(bindings/python)
endif()

if(VAULTGRAPH_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(VAULTGRAPH_FUZZ OR VAULTGRAPH_BUILD_TESTS)
  add_subdirectory(fuzz)          # fuzz harnesses; their replay over the corpora is a test
endif()
if(VAULTGRAPH_BUILD_BENCH)
  add_subdirectory(bench)
endif()

include(cmake/install.cmake)
