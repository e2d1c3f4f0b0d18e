// The pieces of the thrust-in-envelope NLP that both formulations share — over a
// triangulation's weights (thrust_in_envelope.hpp) and over a network's force densities
// (network_thrust_in_envelope.hpp): the envelope rows (T3) with the thickness scale s a
// variable, the joint's half width of (T4), the best-fit objective and the hinge vertices of
// an answer. Heights are the
// variables z_first + i.
#pragma once

#include <vector>

#include "geometry/assessment/envelope.hpp"
#include "geometry/assessment/polynomial_nlp.hpp"

namespace vaultgraph::geometry {

/// (T3) lo_i(s) <= z_i <= hi_i(s) for every vertex with a free height: two rows each, in
/// vertex order, whose bounds are univariate functions of s (nlp.univariate evaluates them
/// with their s-derivatives; nlp.num_univariate = 2 x the number of rows pairs).
void add_envelope_rows(PolynomialNlp& nlp, const Envelope& envelope,
                       const VertexData<Point2>& positions, const VertexData<bool>& free_height,
                       int z_first, int s_var);

/// Whether (T4) applies at support p: the intrados just inside it (1e-6 `nearest` along
/// -outward) lies within half the shell's thickness of the springing plane, i.e. the support
/// sits on the springing (a dome's rim, a barrel's long sides). A support above it — a barrel's
/// gable end, a cross vault's face arch — stands on a wall: there the joint model is the free
/// model (the support height anywhere within the shell), since a_s is 0 at a gable's crown and
/// (T4) would forbid any outward thrust.
bool support_on_springing(const Envelope& envelope, const Point2& p, const Point2& outward,
                          double nearest);

/// (T4) the half width in plan of the base joint at support p: a = t/2 |grad z_m| /
/// sqrt(1 + |grad z_m|^2) (t/2 where the middle surface is vertical, as a dome's at its
/// springing), thickness and slope taken as the limit from inside, 1e-6 `nearest` (the
/// support's shortest edge) along -outward: on the springing outline itself a family may
/// report thickness 0 and slope 0, and a = 0 would pin the support to the springing height.
double half_joint_width(const Envelope& envelope, const Point2& p, const Point2& outward,
                        double nearest);

/// Starts nlp from x (a previous answer in the same variable layout): x0 = x clamped to the
/// variable bounds for every variable that is not fixed, and the thickness scale at s.
void warm_start(PolynomialNlp& nlp, const std::vector<double>& x, int s_var, double s);

/// best_fit (and feasible): f += sum over free heights of (z_i - target_i)^2.
void add_best_fit_objective(SparsePolynomial& f, const VertexData<bool>& free_height,
                            const VertexData<double>& target, int z_first);

/// The hinges of an answer x at thickness scale s: free vertices within 1e-4 of the local
/// thickness of the intrados (appended to intrados) or of the extrados (to extrados).
void find_hinges(const Envelope& envelope, const VertexData<Point2>& positions,
                 const VertexData<bool>& free_height, const double* x, int z_first, double s,
                 std::vector<int>& intrados, std::vector<int>& extrados);

}  // namespace vaultgraph::geometry
