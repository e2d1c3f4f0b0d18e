# nodes/geometry: the plain geometry library (no engine types). One concept per file.
# Grouped by concept (one folder each, with a README). CGAL is included only by
# triangulation/predicates.cpp and triangulation/cgal_triangulation.cpp (compile time).
add_library(vaultgraph_geometry OBJECT
  core/types.cpp
  input/boundary_segments.cpp input/expression.cpp input/formula.cpp input/free_edges.cpp input/plan.cpp input/point_set.cpp input/polygon.cpp input/weights.cpp
  triangulation/cgal_triangulation.cpp triangulation/mesh_topology.cpp triangulation/point_location.cpp triangulation/predicates.cpp triangulation/regular_flip.cpp triangulation/regular_update.cpp triangulation/triangulation.cpp
  equilibrium/height_solve.cpp equilibrium/load_fixed_point.cpp equilibrium/gmres.cpp equilibrium/ldlt_solve.cpp equilibrium/ldlt_split.cpp equilibrium/hodge_star.cpp equilibrium/hodge_star_linear.cpp equilibrium/multigrid.cpp equilibrium/network_metrics.cpp equilibrium/polygon_network.cpp equilibrium/power_diagram.cpp
  processing/cimc_smooth.cpp processing/hermite_grid.cpp processing/odt_remesh.cpp processing/qp_edit.cpp processing/stress_potential.cpp
  optimization/qp_dual_active_set.cpp optimization/qp_interior_point.cpp optimization/qp_normal_matrix.cpp optimization/qp_schur_active_set.cpp optimization/qp_solver.cpp
  fitting/fit_weights.cpp fitting/weights_from_reciprocal.cpp
  assessment/arch_profile.cpp assessment/barrel_envelope.cpp assessment/crossing_vault_envelope.cpp assessment/dome_envelope.cpp assessment/envelope.cpp assessment/mesh_envelope.cpp assessment/plan_locator.cpp assessment/polynomial_nlp.cpp assessment/sparse_polynomial.cpp assessment/thrust_in_envelope.cpp assessment/network_thrust_in_envelope.cpp assessment/thrust_start.cpp assessment/tributary_loads.cpp assessment/envelope_rows.cpp assessment/reduced_best_fit.cpp
  loads/half_sqrt_thirds.cpp loads/load_model.cpp
  io/glb_writer.cpp io/mesh_io.cpp io/mesh_read.cpp io/mesh_read_ply.cpp io/section_svg.cpp io/stream_writers.cpp io/svg_canvas.cpp io/svg_pictures.cpp
)
target_include_directories(vaultgraph_geometry PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/..)
target_link_libraries(vaultgraph_geometry PUBLIC Eigen3::Eigen OpenMeshCore OpenMeshTools CGAL::CGAL muparser::muparser TBB::tbb)
# Ipopt (the thrust-in-envelope solver, assessment/polynomial_nlp.cpp): Debian 12's
# coinor-libipopt-dev 3.11 installs its C++ headers in coin/ (Ipopt >= 3.14: coin-or/).
find_path(IPOPT_CXX_INCLUDE_DIR IpTNLP.hpp PATH_SUFFIXES coin coin-or)
find_library(IPOPT_LIBRARY ipopt)
if(NOT IPOPT_CXX_INCLUDE_DIR OR NOT IPOPT_LIBRARY)
  message(FATAL_ERROR "Ipopt not found (IpTNLP.hpp / libipopt): the thrust-in-envelope solver "
                      "needs it. Debian/Ubuntu: apt-get install coinor-libipopt-dev "
                      "(scripts/install-deps), or set IPOPT_CXX_INCLUDE_DIR and IPOPT_LIBRARY.")
endif()
# SYSTEM: Ipopt's headers are not -Wextra clean; they expect the HAVE_C* of Ipopt's own build
target_include_directories(vaultgraph_geometry SYSTEM PRIVATE ${IPOPT_CXX_INCLUDE_DIR})
set_source_files_properties(assessment/polynomial_nlp.cpp PROPERTIES
  COMPILE_DEFINITIONS "HAVE_CSTDDEF;HAVE_CASSERT;HAVE_CSTDARG;HAVE_CSTDIO")
target_link_libraries(vaultgraph_geometry PUBLIC ${IPOPT_LIBRARY})
vaultgraph_warnings(vaultgraph_geometry)
