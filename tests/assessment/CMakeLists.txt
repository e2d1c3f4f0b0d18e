# Tests of the thrust-in-envelope solver (nodes/geometry/assessment): derivatives, best fit,
# Ipopt against independent solves, the hemispherical dome's minimum thickness.
add_executable(assessment_tests main.cpp test_polynomial_nlp.cpp test_best_fit.cpp test_min_thickness.cpp
  test_network_assessment.cpp test_thrust_start.cpp test_heyman_dome.cpp test_tributary_loads.cpp
  test_plan_outside_envelope.cpp test_thrust_range.cpp
  test_mesh_envelope_checks.cpp test_envelope_families.cpp
  test_second_solve.cpp test_acceptable_point.cpp test_reduced_best_fit.cpp
  test_force_density_variables.cpp)
target_link_libraries(assessment_tests PRIVATE vaultgraph_geometry Catch2::Catch2)
vaultgraph_warnings(assessment_tests)
catch_discover_tests(assessment_tests TEST_PREFIX "assessment: " EXTRA_ARGS --warn NoTests)

# The assessment nodes (Envelope, ThrustInEnvelope) through graphs: inputs they refuse or flag.
add_executable(assessment_node_tests main.cpp test_thrust_node_inputs.cpp test_envelope_node_meshes.cpp
  test_envelope_node_families.cpp test_thrust_node_hinges.cpp)
target_link_libraries(assessment_node_tests PRIVATE vaultgraph Catch2::Catch2)
target_compile_definitions(assessment_node_tests PRIVATE VAULTGRAPH_SOURCE_DIR="${CMAKE_SOURCE_DIR}"
  VAULTGRAPH_BUILD_DIR="${CMAKE_CURRENT_BINARY_DIR}")
vaultgraph_warnings(assessment_node_tests)
catch_discover_tests(assessment_node_tests TEST_PREFIX "assessment nodes: " EXTRA_ARGS --warn NoTests)
