# Test suite (Catch2 v2). `ctest` runs every test case as its own test.
find_package(Catch2 2 REQUIRED)
include(Catch)

add_subdirectory(engine)
add_subdirectory(cli)
if(EXISTS ${CMAKE_CURRENT_SOURCE_DIR}/geometry/CMakeLists.txt)
  add_subdirectory(geometry)
endif()
