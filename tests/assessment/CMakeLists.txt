# Tests of the thrust-in-envelope solver (nodes/geometry/assessment): derivatives, best fit,
# Ipopt against independent solves, the hemispherical dome's minimum thickness.
add_executable(assessment_tests main.cpp test_polynomial_nlp.cpp test_best_fit.cpp test_min_thickness.cpp
  test_network_assessment.cpp test_thrust_start.cpp test_heyman_dome.cpp test_tributary_loads.cpp
  test_second_solve.cpp)
target_link_libraries(assessment_tests PRIVATE vaultgraph_geometry Catch2::Catch2)
vaultgraph_warnings(assessment_tests)
catch_discover_tests(assessment_tests TEST_PREFIX "assessment: " EXTRA_ARGS --warn NoTests)
