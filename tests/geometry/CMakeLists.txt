# Unit tests of the plain geometry library (nodes/geometry). Catch2 v2.
add_executable(geometry_tests
  main.cpp
  test_point_set.cpp
  test_plan.cpp
  test_triangulation.cpp
  test_triangulation_update.cpp
  test_invariants.cpp
  test_mesh_io.cpp
  test_mesh_read.cpp
  test_stream_writers.cpp
  test_force_density_summary.cpp
  test_hermite_grid.cpp
  test_convex_hull.cpp
  test_reactions.cpp
  test_target_rise.cpp
  test_load_derivative.cpp
  test_surface_areas.cpp
  test_ldlt_solve.cpp
  test_svg_pictures.cpp
)
target_link_libraries(geometry_tests PRIVATE vaultgraph_geometry Catch2::Catch2)
vaultgraph_warnings(geometry_tests)
catch_discover_tests(geometry_tests EXTRA_ARGS --warn NoTests)
set_source_files_properties(test_mesh_read.cpp PROPERTIES
  COMPILE_DEFINITIONS VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}")

# The assessment envelopes (issue 15): parametric families, meshes, section pictures.
add_executable(envelope_tests main.cpp test_envelopes.cpp test_mesh_envelope.cpp test_section_svg.cpp)
target_link_libraries(envelope_tests PRIVATE vaultgraph_geometry Catch2::Catch2)
vaultgraph_warnings(envelope_tests)
catch_discover_tests(envelope_tests EXTRA_ARGS --warn NoTests)
