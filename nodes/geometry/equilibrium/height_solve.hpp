// Vertical equilibrium: heights of the thrust network (paper Eq. 2, signs of docs/conventions.md).
//
//   free vertex i:  sum_j r_ij (z_i - z_j) = F_i      (F_i >= 0 downward load)
//   supported i:    z_i = support_z_i                  reaction R_i = F_i - sum_j r_ij (z_i - z_j)
//
// With r >= 0 this is a weighted graph Laplacian restricted to free vertices: symmetric
// positive definite when every free vertex has a path of r != 0 edges to a support.
// Loads (issue 3): per vertex; per power-cell area F_i = c A_i; pressure F_i = f(p_i) *
// (one-ring area / 3); self-weight F_i = t rho (3D one-ring area / 3), iterated to a fixed
// point with the factorization kept.
#pragma once

#include <Eigen/Sparse>
#include <Eigen/SparseCholesky>
#include <functional>
#include <memory>

#include "geometry/equilibrium/load_fixed_point.hpp"
#include "geometry/equilibrium/power_diagram.hpp"

namespace vaultgraph::geometry {

/// The solved surface. Vertex indices are the triangulation's; hidden vertices are not part
/// of the network (no faces / edges, z = 0, load 0).
struct ThrustNetwork {
  VertexData<Point3> vertices;       ///< (x, y, z)
  std::vector<Face> faces;           ///< CCW in xy
  EdgeData<Edge> edges;              ///< i < j, sorted (MeshTopology order)
  EdgeData<double> force_densities;  ///< r_e (>= 0 compression)
  EdgeData<double> axial_forces;     ///< r_e * |3D edge| (force units)
  VertexData<double> loads;          ///< F_i, downward
  VertexData<bool> supported;
  VertexData<bool> hidden;
  VertexData<double> reactions;  ///< upward support reaction R_i; 0 on free vertices
  /// the 3D force the support exerts on the network, R_s = (sum_j r_sj (p_j - p_s), R_s^z)
  /// (kN; horizontal part from the incident edge forces, vertical = reactions); 0 when free
  VertexData<Point3> reaction_vectors;
  VertexData<double> power_cell_areas;  ///< A_i from the dual
  double residual_max = 0;              ///< max |sum_j r_ij (z_i - z_j) - F_i| over free i
  double residual_rms = 0;
  int iterations = 1;  ///< self-weight fixed-point iterations (1 otherwise)
  int solves = 1;      ///< height solves in all (fixed point, Newton's GMRES; 1 for one solve)
  /// the factor applied to all force densities (target rise / height; 1 otherwise):
  /// force_densities are lambda times the given ones, the force diagram scaled by lambda
  double lambda = 1;
  int cg_iterations = 0;  ///< multigrid path: CG iterations of the last solve (0: direct)
};

/// How the SPD height system is solved.
///  direct:    SimplicialLDLT; the symbolic analysis (AMD + elimination tree) is kept while the
///             pattern is unchanged, factorize() is one numeric factorization, solve() two
///             triangular solves (ldlt_solve.hpp; above nnz(L) kLdltSplitMinEntries on two
///             cores on L's elimination tree cut once per pattern, ldlt_split.hpp). Exact;
///             pivots checked (tension -> error). Fill
///             grows as n^1.5: 0.36 s at 1e5 free vertices, 16-23 s at 1e6 here.
///  multigrid: smoothed-aggregation AMG preconditioned CG (multigrid.hpp) to a relative
///             residual of `tolerance`; factorize() = AMG setup, solve() warm-starts from
///             the previous solution. 0.22 s at 1e5, ~3 s at 1e6 here.
///  automatic: multigrid above `multigrid_threshold` free vertices, direct below.
enum class SolveMethod { automatic, direct, multigrid };
struct HeightSolverOptions {
  SolveMethod method = SolveMethod::automatic;
  /// Where multigrid starts. One cold solve_heights (jittered grid, this VM) crosses over at
  /// ~40k free vertices (direct 0.092 s vs multigrid 0.087 s; 0.36 vs 0.22 s at 1e5), but a
  /// HeightSolve with the solver kept (pool) and a self-weight fixed point (~10-20 solves)
  /// favours the direct path well beyond: graphs/dome.json (bench/engine/move_bench),
  /// an ld.density move at 1e5 vertices 0.34 s direct vs 1.3 s multigrid, at 2.5e5 0.96 vs
  /// 3.5 s, the first evaluation 1.1 vs 1.4 s and 2.9 vs 3.7 s; peak RSS 330 vs 306 MiB at
  /// 1e5, 542 vs 457 MiB at 2.5e5 (the LDLT fill grows as n log n here, the AMG as n).
  int multigrid_threshold = 250000;
  /// multigrid stop: |b - A x| <= tolerance |b| ...
  double tolerance = 1e-10;
  /// ... or, whichever comes first, estimated max |z - z_exact| <= height_tolerance max |z|
  /// (0: residual test only). Why 1e-9: the heights of the network approximate the surface
  /// with an O(h^2) discretisation error, max |z - s| ~ 0.06 h^2 on [-1,1]^2 in the Fig. 8
  /// test, i.e. ~0.2 h^2 relative; at 1e6 points on the unit square (h = 1e-3) that is
  /// ~2e-7, so an algebraic error of 1e-9 is <= 0.5 % of it (and less at fewer points).
  /// Measured at 1e6: 1e-9 is reached after ~17 iterations (relative residual ~1e-6); the
  /// residual test alone needs 25 for 1e-10. Tests check the estimate against LDLT.
  double height_tolerance = 1e-9;

  bool operator==(const HeightSolverOptions& o) const {
    return method == o.method && multigrid_threshold == o.multigrid_threshold &&
           tolerance == o.tolerance && height_tolerance == o.height_tolerance;
  }
};

/// Solver object for repeated solves on one connectivity (see SolveMethod for what is kept).
class HeightSolver {
 public:
  /// @param topo   connectivity (edges); @param fixed  #V flags, true = z prescribed
  ///               (supported or hidden). Cost: the direct path's symbolic analysis.
  HeightSolver(const MeshTopology& topo, const VertexData<bool>& fixed,
               const HeightSolverOptions& options = {});
  /// The method actually used (automatic resolved).
  SolveMethod method() const;
  /// CG iterations of the last multigrid solve (0 for direct).
  int last_iterations() const;
  ~HeightSolver();
  HeightSolver(HeightSolver&&) noexcept;
  HeightSolver& operator=(HeightSolver&&) noexcept;

  /// True when this solver's pattern fits (same edges and fixed set): reuse it.
  bool same_pattern(const MeshTopology& topo, const VertexData<bool>& fixed) const;
  /// True when factorize() was last called with exactly these force densities.
  bool factorized_for(const EdgeData<double>& r) const;
  /// Forget the previous solution, so the next multigrid solve starts from zero (its
  /// result then depends only on the system, not on what was solved before).
  void reset_warm_start();
  /// Approximate heap bytes held (pattern, factorization or multigrid hierarchy).
  std::size_t approx_bytes() const;

  /// Numeric factorization for force densities r (#E). Throws GeometryError naming a free
  /// vertex with no path (through r != 0 edges) to a fixed vertex, or when the matrix is not
  /// positive definite (tension edges), or on non-finite r.
  void factorize(const EdgeData<double>& r);
  /// z (#V): free vertices solved for loads F (#V), fixed ones copied from z_fixed (#V).
  /// `accuracy` > height_tolerance: the multigrid path may stop at that estimated relative
  /// height error (an inexact solve for a fixed point's early steps); the direct one is exact.
  /// One solve at a time per solver: its scratch and the multigrid warm start are members.
  VertexData<double> solve(const VertexData<double>& F, const VertexData<double>& z_fixed,
                           double accuracy = 0) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

/// Loads F_i = c A_i from the power-cell areas (free vertices; 0 on fixed ones).
VertexData<double> loads_per_cell_area(const PowerDiagram& d, double c);
/// Loads F_i = f_i * (sum of the planar areas of the faces around i) / 3, f per vertex.
VertexData<double> loads_pressure(const PowerDiagram& d, const VertexData<double>& f);
/// Tributary 3D area (sum of the 3D areas of the faces around i) / 3 for heights z.
VertexData<double> tributary_areas_3d(const PowerDiagram& d, const VertexData<double>& z);

/// Completes a network whose vertices (with z), edges, force densities, loads, supported and
/// hidden flags are set: axial forces r_e |3D edge|, support reactions R_i = F_i - sum_j
/// r_ij (z_i - z_j) on the supported vertices with their horizontal parts sum_j r_sj (p_j - p_s)
/// (reaction_vectors), and the residual (max, rms) of the free ones.
/// Hidden vertices take no part (their load is set to 0).
void complete_equilibrium(ThrustNetwork& net);

/// The vertices whose height is prescribed: supported or hidden (#V).
VertexData<bool> fixed_vertices(const PowerDiagram& d);

/// One solve of Eq. 2 for loads F (#V, downward); supports at support_z.
ThrustNetwork solve_heights(const PowerDiagram& d, const EdgeData<double>& r,
                            const VertexData<double>& F, const HeightSolverOptions& options = {});
/// Same with a solver already factorized for (d.topology, fixed_vertices(d), r), e.g. one
/// kept from an earlier solve on the same connectivity.
ThrustNetwork solve_heights(const PowerDiagram& d, const EdgeData<double>& r,
                            const VertexData<double>& F, const HeightSolver& solver);

/// Loads F(z) of the network's heights z (#V each), e.g. self-weight t rho A3(z).
using HeightLoads = std::function<VertexData<double>(const VertexData<double>&)>;
/// Heights for loads F(z) (constant_loads: F does not depend on z, one solve), with all force
/// densities scaled by the lambda that meets `target` (load_fixed_point.hpp; none: lambda =
/// 1). The network's force_densities are lambda r; its `lambda` and `iterations` are set.
/// The solver is factorized for (d.topology, fixed_vertices(d), r).
ThrustNetwork solve_loaded(const PowerDiagram& d, const EdgeData<double>& r,
                           const HeightLoads& loads, bool constant_loads,
                           const HeightTarget& target, const LoadFixedPointOptions& options,
                           const HeightSolver& solver);
/// The larger side of the xy bounding box of the non-hidden vertices.
double plan_span(const PowerDiagram& d);

struct SelfWeightOptions {
  double thickness = 0.1, density = 1.0;
  int max_iterations = 100;
  double tolerance = 1e-10;  ///< stop when max |F_new - F_old| <= tolerance * max |F|
  HeightSolverOptions solver;
};
/// Self-weight F_i = t rho A3_i(z), fixed point z = solve(F(z)) starting from planar areas,
/// Anderson-accelerated (load_fixed_point.hpp). Throws GeometryError when it has not
/// converged after max_iterations, and, when no fixed point exists, says by how much the
/// force densities must be scaled.
ThrustNetwork solve_self_weight(const PowerDiagram& d, const EdgeData<double>& r,
                                const SelfWeightOptions& options);
/// Same with a solver already factorized for (d.topology, fixed_vertices(d), r).
ThrustNetwork solve_self_weight(const PowerDiagram& d, const EdgeData<double>& r,
                                const SelfWeightOptions& options, const HeightSolver& solver);

}  // namespace vaultgraph::geometry
