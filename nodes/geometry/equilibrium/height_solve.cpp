// Vertical equilibrium solve (see height_solve.hpp).
#include "geometry/equilibrium/height_solve.hpp"

#include "geometry/core/parallel.hpp"
#include "geometry/equilibrium/ldlt_solve.hpp"
#include "geometry/equilibrium/multigrid.hpp"
#include "geometry/loads/load_model.hpp"

#include <Eigen/Geometry>
#include <array>
#include <cmath>
#include <memory>

namespace vaultgraph::geometry {

struct HeightSolver::Impl {
  int nv = 0;
  EdgeData<Edge> edges;
  VertexData<bool> fixed;
  std::vector<int> slot;  // vertex -> unknown index or -1
  int n = 0;
  Eigen::SparseMatrix<double> A;
  // value positions inside A (CSC, lower triangle used by LDLT but we fill both halves)
  std::vector<int> pos_ij, pos_ji;  // per edge, -1 when absent
  std::vector<int> diag_pos;        // per vertex, -1 when fixed
  Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> ldlt;
  Eigen::VectorXd ldlt_diagonal;  // D of the factor (Eigen's vectorD() is a copy each call)
  // the factor's elimination tree split for two cores (ldlt_split.hpp; empty below
  // kLdltSplitMinEntries): L's pattern is fixed by analyzePattern, so it is cut once, on the
  // first factorization
  LdltSplit ldlt_split;
  bool ldlt_split_done = false;
  SolveMethod method = SolveMethod::direct;
  AmgSolver amg;
  mutable Eigen::VectorXd last_x;      // warm start of the multigrid path
  mutable Eigen::VectorXd solve_work;  // the direct path's scratch (3 n with a split), kept
  mutable int last_iterations = 0;
  EdgeData<double> r;
  // edges from a free vertex to a fixed one, in edge order: {unknown index, edge, fixed
  // vertex}; a solve moves r_e z_fixed onto the right-hand side along these only
  std::vector<std::array<int, 3>> to_fixed;
};

HeightSolver::HeightSolver(const MeshTopology& topo, const VertexData<bool>& fixed,
                           const HeightSolverOptions& options)
    : impl_(std::make_unique<Impl>()) {
  Impl& m = *impl_;
  {
    AmgSolver::Options ao;
    ao.tolerance = options.tolerance;
    ao.height_tolerance = options.height_tolerance;
    m.amg = AmgSolver(ao);
  }
  m.nv = topo.num_vertices;
  m.edges = topo.edges;
  m.fixed = fixed;
  m.slot.assign(m.nv, -1);
  for (int i = 0; i < m.nv; ++i)
    if (!fixed[i]) m.slot[i] = m.n++;
  for (std::size_t e = 0; e < m.edges.size(); ++e) {
    const auto [i, j] = m.edges[e];
    if (m.slot[i] >= 0 && m.slot[j] < 0) m.to_fixed.push_back({m.slot[i], int(e), j});
    if (m.slot[j] >= 0 && m.slot[i] < 0) m.to_fixed.push_back({m.slot[j], int(e), i});
  }
  // CSC pattern built column by column from the vertex rings (no triplet sort): column
  // slot[v] holds the diagonal and the free neighbours of v, rows ascending. Per edge we keep
  // the value positions of (i,j), (j,i), (i,i), (j,j) so factorize() is a plain scatter.
  // Two parallel passes over the vertices: column sizes (1 + free neighbours), then every
  // column written at its place in A's own arrays (no temporary pattern copy).
  const std::size_t ne = m.edges.size();
  m.pos_ij.assign(ne, -1);
  m.pos_ji.assign(ne, -1);
  m.A.resize(m.n, m.n);
  int* outer = m.A.outerIndexPtr();
  std::vector<int> column_size(m.n);
  parallel_chunks(m.nv, kParallelChunk, [&](int v0, int v1) {
    for (int v = v0; v < v1; ++v)
      if (m.slot[v] >= 0) {
        int c = 1;
        for (int u : topo.vertex_neighbors[v])
          c += m.slot[u] >= 0;
        column_size[m.slot[v]] = c;
      }
  });
  outer[0] = 0;
  for (int j = 0; j < m.n; ++j)
    outer[j + 1] = outer[j] + column_size[j];
  m.A.resizeNonZeros(outer[m.n]);
  int* inner = m.A.innerIndexPtr();
  std::vector<int>& diag_pos = m.diag_pos;
  diag_pos.assign(m.nv, -1);
  parallel_chunks(m.nv, kParallelChunk, [&](int v0, int v1) {
    std::vector<std::pair<int, int>> col;  // (row, edge or -1 for the diagonal)
    for (int v = v0; v < v1; ++v) {
      if (m.slot[v] < 0) continue;
      col.clear();
      col.push_back({m.slot[v], -1});
      const auto nb = topo.vertex_neighbors[v];
      const auto ed = topo.vertex_edges[v];
      for (std::size_t k = 0; k < nb.size(); ++k)
        if (m.slot[nb[k]] >= 0) col.push_back({m.slot[nb[k]], ed[k]});
      std::sort(col.begin(), col.end());
      int pos = outer[m.slot[v]];
      for (const auto& [row, e] : col) {
        inner[pos] = row;
        if (e < 0) {
          diag_pos[v] = pos;
        } else if (m.edges[e][0] == v) {
          m.pos_ji[e] = pos;  // entry (slot j, slot i) lives in column i
        } else {
          m.pos_ij[e] = pos;  // entry (slot i, slot j) lives in column j
        }
        ++pos;
      }
    }
  });
  const int count = outer[m.n];
  parallel_chunks(count, 1 << 16, [&](int p0, int p1) {
    std::fill(m.A.valuePtr() + p0, m.A.valuePtr() + p1, 1.0);
  });
  m.method = options.method;
  if (m.method == SolveMethod::automatic)
    m.method = m.n > options.multigrid_threshold ? SolveMethod::multigrid : SolveMethod::direct;
  if (m.n > 0 && m.method == SolveMethod::direct) m.ldlt.analyzePattern(m.A);
}

HeightSolver::~HeightSolver() = default;
HeightSolver::HeightSolver(HeightSolver&&) noexcept = default;
HeightSolver& HeightSolver::operator=(HeightSolver&&) noexcept = default;

SolveMethod HeightSolver::method() const {
  return impl_->method;
}
int HeightSolver::last_iterations() const {
  return impl_->last_iterations;
}

bool HeightSolver::same_pattern(const MeshTopology& topo, const VertexData<bool>& fixed) const {
  return topo.edges == impl_->edges && fixed == impl_->fixed;
}

bool HeightSolver::factorized_for(const EdgeData<double>& r) const {
  return !impl_->r.empty() && r == impl_->r;
}

void HeightSolver::reset_warm_start() {
  impl_->last_x.resize(0);
}

std::size_t HeightSolver::approx_bytes() const {
  const Impl& m = *impl_;
  std::size_t bytes = m.edges.size() * (sizeof(Edge) + 2 * sizeof(int) + sizeof(double)) +
                      m.slot.size() * (2 * sizeof(int) + 1) +
                      m.to_fixed.size() * sizeof(m.to_fixed[0]) +
                      static_cast<std::size_t>(m.A.nonZeros()) * (sizeof(double) + sizeof(int));
  if (m.method == SolveMethod::direct)  // the factor L of LDLT, its D and its split
    bytes += static_cast<std::size_t>(m.ldlt.matrixL().nestedExpression().nonZeros()) *
                 (sizeof(double) + sizeof(int)) +
             static_cast<std::size_t>(m.ldlt_diagonal.size()) * sizeof(double) +
             (m.ldlt_split.own_end.size() * 2 + m.ldlt_split.top.size()) * sizeof(int);
  else  // the hierarchy holds the fine matrix (m.A is empty then)
    bytes += m.amg.approx_bytes();
  return bytes;
}

void HeightSolver::factorize(const EdgeData<double>& r) {
  Impl& m = *impl_;
  if (r.size() != m.edges.size())
    throw GeometryError(std::to_string(r.size()) + " force densities given for " +
                        std::to_string(m.edges.size()) + " edges");
  double rmax = 0;
  for (std::size_t e = 0; e < r.size(); ++e) {
    if (!std::isfinite(r[e]))
      throw GeometryError("force density of edge " + std::to_string(e) + " (" +
                          std::to_string(m.edges[e][0]) + ", " + std::to_string(m.edges[e][1]) +
                          ") is not finite");
    rmax = std::max(rmax, std::abs(r[e]));
  }
  // every free vertex needs a path of r != 0 edges to a fixed vertex: union-find over those
  // edges, then every component holding a free vertex must hold a fixed one
  {
    const double eps = 1e-14 * rmax;
    std::vector<int> parent(m.nv);
    for (int i = 0; i < m.nv; ++i)
      parent[i] = i;
    auto root = [&](int i) {
      while (parent[i] != i)
        i = parent[i] = parent[parent[i]];
      return i;
    };
    for (std::size_t e = 0; e < r.size(); ++e)
      if (std::abs(r[e]) > eps) {
        const int a = root(m.edges[e][0]), b = root(m.edges[e][1]);
        if (a != b) parent[std::max(a, b)] = std::min(a, b);
      }
    std::vector<char> anchored(m.nv, 0);
    for (int i = 0; i < m.nv; ++i)
      if (m.fixed[i]) anchored[root(i)] = 1;
    for (int i = 0; i < m.nv; ++i)
      if (!m.fixed[i] && !anchored[root(i)])
        throw GeometryError("free vertex " + std::to_string(i) +
                            " has no path to a support (through edges with non-zero force "
                            "density); its height is undetermined");
  }
  if (m.A.nonZeros() == 0 && m.n > 0) {  // multigrid path: the matrix lives in the AMG
    Eigen::SparseMatrix<double> A = m.amg.release_matrix();
    m.A.swap(A);
  }
  double* val = m.A.valuePtr();
  std::fill(val, val + m.A.nonZeros(), 0.0);
  for (std::size_t e = 0; e < r.size(); ++e) {
    // row i: + r (z_i - z_j)
    const int pi = m.diag_pos[m.edges[e][0]], pj = m.diag_pos[m.edges[e][1]];
    if (pi >= 0) val[pi] += r[e];
    if (pj >= 0) val[pj] += r[e];
    if (m.pos_ij[e] >= 0) val[m.pos_ij[e]] -= r[e], val[m.pos_ji[e]] -= r[e];
  }
  m.r = r;
  if (m.n == 0) return;
  if (m.method == SolveMethod::multigrid) {
    for (int v = 0; v < m.nv; ++v)
      if (m.diag_pos[v] >= 0 && !(val[m.diag_pos[v]] > 0))
        throw GeometryError("height system is not positive definite (free vertex " +
                            std::to_string(v) + " has non-positive total force density)");
    m.amg.compute(std::move(m.A));  // swapped in, m.A left empty (no second copy)
    return;
  }
  m.ldlt.factorize(m.A);
  if (m.ldlt.info() != Eigen::Success)
    throw GeometryError("height system could not be factorized (singular matrix)");
  m.ldlt_diagonal = m.ldlt.vectorD();
  if (!m.ldlt_split_done) {
    m.ldlt_split =
        split_elimination_tree(m.ldlt.matrixL().nestedExpression(), kLdltSplitMinEntries);
    m.ldlt_split_done = true;
  }
  const Eigen::VectorXd& D = m.ldlt_diagonal;
  for (int k = 0; k < m.n; ++k)
    if (!(D(k) > 0))
      throw GeometryError(
          "height system is not positive definite (tension edges make the "
          "vertical equilibrium indefinite); min pivot " +
          std::to_string(D.minCoeff()));
}

VertexData<double> HeightSolver::solve(const VertexData<double>& F,
                                       const VertexData<double>& z_fixed, double accuracy) const {
  const Impl& m = *impl_;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(m.n);
  for (int i = 0; i < m.nv; ++i) {
    if (m.slot[i] < 0) continue;
    if (!std::isfinite(F[i]))
      throw GeometryError("load of vertex " + std::to_string(i) + " is not finite");
    b(m.slot[i]) = F[i];
  }
  // move fixed neighbours to the right-hand side: r_ij z_j
  for (const auto& [row, e, j] : m.to_fixed)
    b(row) += m.r[e] * z_fixed[j];
  VertexData<double> z = z_fixed;
  if (m.n > 0) {
    Eigen::VectorXd x;
    if (m.method == SolveMethod::multigrid) {
      x = m.amg.solve(b, m.last_x.size() == m.n ? &m.last_x : nullptr, accuracy);
      m.last_x = x;
      m.last_iterations = m.amg.iterations();
    } else {
      ldlt_solve_in_place(m.ldlt, m.ldlt_diagonal, m.ldlt_split, b, m.solve_work);
      x.swap(b);
    }
    for (int i = 0; i < m.nv; ++i)
      if (m.slot[i] >= 0) {
        z[i] = x(m.slot[i]);
        if (!std::isfinite(z[i]))
          throw GeometryError("height of vertex " + std::to_string(i) + " is not finite");
      }
  }
  return z;
}

VertexData<bool> fixed_vertices(const PowerDiagram& d) {
  const auto& t = d.triangulation;
  VertexData<bool> fixed(t.points.size());
  for (std::size_t i = 0; i < fixed.size(); ++i)
    fixed[i] = t.supported[i] || d.topology.isolated[i];
  return fixed;
}

VertexData<double> loads_per_cell_area(const PowerDiagram& d, double c) {
  const auto fixed = fixed_vertices(d);
  VertexData<double> F(fixed.size(), 0.0);
  for (std::size_t i = 0; i < F.size(); ++i)
    if (!fixed[i]) F[i] = c * d.cell_areas[i];
  return F;
}

VertexData<double> loads_pressure(const PowerDiagram& d, const VertexData<double>& f) {
  VertexData<double> F = plan_tributary_areas(d.triangulation.points, d.topology.faces);
  for (std::size_t i = 0; i < F.size(); ++i)
    F[i] *= f[i];
  return F;
}

VertexData<double> tributary_areas_3d(const PowerDiagram& d, const VertexData<double>& z) {
  return surface_tributary_areas(d.triangulation.points, d.topology.faces, z);
}

static ThrustNetwork assemble(const PowerDiagram& d, const EdgeData<double>& r,
                              const VertexData<double>& F, const VertexData<double>& z) {
  const auto& t = d.triangulation;
  const auto& topo = d.topology;
  ThrustNetwork net;
  const std::size_t nv = t.points.size();
  net.vertices.resize(nv);
  for (std::size_t i = 0; i < nv; ++i)
    net.vertices[i] = Point3(t.points[i].x(), t.points[i].y(), z[i]);
  net.faces = t.faces;
  net.edges = topo.edges;
  net.force_densities = r;
  net.loads = F;
  net.supported = t.supported;
  net.hidden = topo.isolated;
  net.power_cell_areas = d.cell_areas;
  complete_equilibrium(net);
  return net;
}

void complete_equilibrium(ThrustNetwork& net) {
  const std::size_t nv = net.vertices.size();
  net.axial_forces.resize(net.edges.size());
  VertexData<double> sum(nv, 0.0);  // sum_j r_ij (z_i - z_j)
  net.reaction_vectors.assign(nv, Point3::Zero());
  for (std::size_t e = 0; e < net.edges.size(); ++e) {
    const auto [i, j] = net.edges[e];
    const double r = net.force_densities[e], zi = net.vertices[i].z(), zj = net.vertices[j].z();
    net.axial_forces[e] = r * (net.vertices[j] - net.vertices[i]).norm();
    sum[i] += r * (zi - zj);
    sum[j] += r * (zj - zi);
    if (net.supported[i] || net.supported[j]) {  // horizontal reaction sum_j r_sj (p_j - p_s)
      const double dx = net.vertices[j].x() - net.vertices[i].x();
      const double dy = net.vertices[j].y() - net.vertices[i].y();
      net.reaction_vectors[i] += Point3(r * dx, r * dy, 0);
      net.reaction_vectors[j] -= Point3(r * dx, r * dy, 0);
    }
  }
  net.reactions.assign(nv, 0.0);
  net.residual_max = 0;
  double sq = 0;
  int nfree = 0;
  for (std::size_t i = 0; i < nv; ++i) {
    if (net.hidden[i]) {
      net.loads[i] = 0;
      net.reaction_vectors[i] = Point3::Zero();
      continue;
    }
    if (net.supported[i]) {
      net.reactions[i] = net.loads[i] - sum[i];
      net.reaction_vectors[i].z() = net.reactions[i];
    } else {
      net.reaction_vectors[i] = Point3::Zero();
      const double res = std::abs(sum[i] - net.loads[i]);
      net.residual_max = std::max(net.residual_max, res);
      sq += res * res;
      ++nfree;
    }
  }
  net.residual_rms = nfree ? std::sqrt(sq / nfree) : 0.0;
}

static VertexData<double> fixed_heights(const PowerDiagram& d) {
  const auto& t = d.triangulation;
  VertexData<double> z(t.points.size(), 0.0);
  for (std::size_t i = 0; i < z.size(); ++i)
    if (t.supported[i] && !d.topology.isolated[i]) z[i] = t.support_z[i];
  return z;
}

ThrustNetwork solve_heights(const PowerDiagram& d, const EdgeData<double>& r,
                            const VertexData<double>& F, const HeightSolverOptions& options) {
  if (F.size() != d.triangulation.points.size())
    throw GeometryError(std::to_string(F.size()) + " loads given for " +
                        std::to_string(d.triangulation.points.size()) + " vertices");
  VertexData<double> z;
  int cg_iterations = 0;
  {
    HeightSolver solver(d.topology, fixed_vertices(d), options);
    solver.factorize(r);
    z = solver.solve(F, fixed_heights(d));
    cg_iterations = solver.last_iterations();
  }  // solver freed before the network is assembled: its memory is reused (fewer page faults)
  ThrustNetwork net = assemble(d, r, F, z);
  net.cg_iterations = cg_iterations;
  return net;
}

ThrustNetwork solve_heights(const PowerDiagram& d, const EdgeData<double>& r,
                            const VertexData<double>& F, const HeightSolver& solver) {
  if (F.size() != d.triangulation.points.size())
    throw GeometryError(std::to_string(F.size()) + " loads given for " +
                        std::to_string(d.triangulation.points.size()) + " vertices");
  ThrustNetwork net = assemble(d, r, F, solver.solve(F, fixed_heights(d)));
  net.cg_iterations = solver.last_iterations();
  return net;
}

ThrustNetwork solve_self_weight(const PowerDiagram& d, const EdgeData<double>& r,
                                const SelfWeightOptions& o) {
  HeightSolver solver(d.topology, fixed_vertices(d), o.solver);
  solver.factorize(r);
  return solve_self_weight(d, r, o, solver);
}

ThrustNetwork solve_loaded(const PowerDiagram& d, const EdgeData<double>& r,
                           const HeightLoads& loads, bool constant_loads,
                           const HeightTarget& target, const LoadFixedPointOptions& options,
                           const HeightSolver& solver) {
  HeightTarget t = target;
  t.hidden = d.topology.isolated;
  LoadFixedPointOptions o = options;
  if (o.span == 0) o.span = plan_span(d);
  const auto solve = [&](const VertexData<double>& F, const VertexData<double>& zf,
                         double accuracy) { return solver.solve(F, zf, accuracy); };
  const LoadFixedPointResult x = solve_load_fixed_point(solve, loads, fixed_heights(d),
                                                        fixed_vertices(d), constant_loads, t, o);
  EdgeData<double> scaled = r;
  if (x.lambda != 1)
    for (double& v : scaled)
      v *= x.lambda;
  ThrustNetwork net = assemble(d, scaled, x.F, x.z);
  net.iterations = x.iterations;
  net.solves = x.solves;
  net.lambda = x.lambda;
  net.cg_iterations = solver.last_iterations();
  return net;
}

double plan_span(const PowerDiagram& d) {
  Eigen::AlignedBox2d box;
  for (std::size_t i = 0; i < d.triangulation.points.size(); ++i)
    if (!d.topology.isolated[i]) box.extend(d.triangulation.points[i]);
  return box.isEmpty() ? 0.0 : box.sizes().maxCoeff();
}

ThrustNetwork solve_self_weight(const PowerDiagram& d, const EdgeData<double>& r,
                                const SelfWeightOptions& o, const HeightSolver& solver) {
  const double tr = o.thickness * o.density;
  const HeightLoads loads = [&](const VertexData<double>& z) {
    VertexData<double> F = tributary_areas_3d(d, z);
    for (double& f : F)
      f *= tr;
    return F;
  };
  LoadFixedPointOptions fp;
  fp.max_iterations = o.max_iterations;
  fp.tolerance = o.tolerance;
  fp.loads_jacobian = [&](const VertexData<double>& z) {
    auto area =
        std::make_shared<const SurfaceAreaJacobian>(d.triangulation.points, d.topology.faces, z);
    return [area, tr](const VertexData<double>& dz) {
      VertexData<double> dF = area->apply(dz);
      for (double& f : dF)
        f *= tr;
      return dF;
    };
  };
  return solve_loaded(d, r, loads, false, {}, fp, solver);
}

}  // namespace vaultgraph::geometry
