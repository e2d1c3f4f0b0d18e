// The weights' formulation with the force densities as variables (force_densities_as_variables,
// thrust_in_envelope.hpp:
// r_k = x[2n + 1 + k], tied to the weights by the linear rows (T2a) r = A w + c0, so that
// (T2) r >= eps is a variable bound): at every answer the r the constraints saw are the
// power diagram's of the answer's weights (Eq. 5), and the network is in equilibrium with them.
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/assessment/thrust_in_envelope.hpp"
#include "hemisphere_envelope.hpp"
#include "sphere_dome.hpp"

using namespace vaultgraph::geometry;

TEST_CASE(
    "Force densities as variables: r = *1(w) at the answer, r >= eps, (T1) holds with the "
    "weights' r") {
  const Triangulation tri = fixtures::ring_dome_triangulation(1.0, 4, 0.3);  // 61 vertices
  const auto dome = fixtures::unit_hemisphere(0.1);
  for (const SupportModel model : {SupportModel::fixed, SupportModel::joint}) {
    INFO(to_string(model) << " supports");
    ThrustInEnvelopeOptions o;
    o.objective = AssessmentObjective::min_thickness;
    o.supports = model;
    o.joint_continuation = false;
    o.force_densities_as_variables = true;
    const ThrustProblem P = build_thrust_problem(tri, *dome, o);
    const int rows = static_cast<int>(P.star.edges.size());
    REQUIRE(P.nlp.num_variables == 2 * P.n + 1 + rows);
    // the start: r from the start's weights, and (T2) a bound, no row
    const EdgeData<double> r0 = P.force_densities(P.nlp.x0.data());
    for (int k = 0; k < rows; ++k) {
      CHECK(P.nlp.x0[P.r(k)] == Approx(std::max(r0[P.star.edges[k]], P.eps)).epsilon(1e-12));
      CHECK(P.nlp.x_lo[P.r(k)] == P.eps);
    }
    const ThrustAssessment a = solve_thrust_problem(P, tri, *dome, o);
    REQUIRE(a.feasible);
    const double* x = a.solution.data();
    const EdgeData<double> r = P.force_densities(x);  // A w + c0 of the answer's weights
    // Ipopt holds the rows (T2a) to its tolerance on its (gradient-)scaled rows, ~1e-9 of
    // their terms' size (measured up to 1.02e-9 here): r is a difference of terms A_kv w_v
    // ~500 times larger than itself; the bound r >= eps is relaxed by Ipopt's 1e-8
    const Eigen::SparseMatrix<double, Eigen::RowMajor> A = P.star.A;
    for (int k = 0; k < rows; ++k) {
      double terms = std::abs(P.star.c0[k]);
      for (Eigen::SparseMatrix<double, Eigen::RowMajor>::InnerIterator it(A, k); it; ++it)
        terms += std::abs(it.value() * x[P.w(static_cast<int>(it.col()))]);
      CHECK(std::abs(x[P.r(k)] - r[P.star.edges[k]]) <= 1e-8 * terms);
      CHECK(r[P.star.edges[k]] >= P.eps - 1e-8 * terms);
    }
    // (T1) with the weights' r: sum_j r_ij (z_i - z_j) = s f_i at every free vertex
    const double s = a.thickness_scale;
    for (int i : P.free_vertices) {
      double sum = 0;
      for (std::size_t e = 0; e < P.topology.vertex_edges[i].size(); ++e) {
        const int edge = P.topology.vertex_edges[i][e], j = P.topology.vertex_neighbors[i][e];
        sum += r[edge] * (x[P.z(i)] - x[P.z(j)]);
      }
      CHECK(sum == Approx(s * P.unit_loads[i]).epsilon(1e-6).margin(1e-9));
    }
  }
}
