# nodes/geometry: the plain geometry library (no engine types). One concept per file.
add_library(vaultgraph_geometry OBJECT
  placeholder.cpp
)
target_include_directories(vaultgraph_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vaultgraph_geometry PUBLIC Eigen3::Eigen OpenMeshCore CGAL::CGAL muparser::muparser)
vaultgraph_warnings(vaultgraph_geometry)
