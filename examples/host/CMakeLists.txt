# An embedding host built against an installed vaultgraph:
#   cmake -S examples/host -B build-host -DCMAKE_PREFIX_PATH=/path/to/prefix
cmake_minimum_required(VERSION 3.25)
project(vaultgraph_host LANGUAGES CXX)
set(CMAKE_CXX_STANDARD 17)
find_package(vaultgraph 0.1 REQUIRED)
add_executable(vaultgraph_host main.cpp)
target_link_libraries(vaultgraph_host PRIVATE vaultgraph::vaultgraph)
