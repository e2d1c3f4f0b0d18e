# nodes/geometry: the plain geometry library (no engine types). One concept per file.
# CGAL is included only by predicates.cpp and cgal_triangulation.cpp (compile time).
add_library(vaultgraph_geometry OBJECT
  types.cpp
  polygon.cpp
  point_set.cpp
  expression.cpp
  weights.cpp
  boundary_segments.cpp
  mesh_topology.cpp
  predicates.cpp
  cgal_triangulation.cpp
  regular_flip.cpp
  regular_update.cpp
  triangulation.cpp
  power_diagram.cpp
  hodge_star.cpp
  height_solve.cpp
  multigrid.cpp
  mesh_io.cpp
  hodge_star_linear.cpp
  point_location.cpp
  hermite_grid.cpp
  stress_potential.cpp
  cimc_smooth.cpp
  odt_remesh.cpp
  qp_dual_active_set.cpp
  qp_normal_matrix.cpp
  qp_interior_point.cpp
  qp_solver.cpp
  qp_edit.cpp
  fit_weights.cpp
  weights_from_reciprocal.cpp
  network_metrics.cpp
  polygon_network.cpp
)
target_include_directories(vaultgraph_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vaultgraph_geometry PUBLIC Eigen3::Eigen OpenMeshCore OpenMeshTools CGAL::CGAL muparser::muparser TBB::tbb)
vaultgraph_warnings(vaultgraph_geometry)
