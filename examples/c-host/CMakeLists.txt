# A C host built against an installed vaultgraph:
#   cmake -S examples/c-host -B build-c-host -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.25)
project(vaultgraph_c_host LANGUAGES C CXX)  # CXX only for the package's C++ usage requirements
find_package(vaultgraph 0.1 REQUIRED)
add_executable(vaultgraph_c_host main.c)
set_target_properties(vaultgraph_c_host PROPERTIES C_STANDARD 99)
target_link_libraries(vaultgraph_c_host PRIVATE vaultgraph::vaultgraph)
