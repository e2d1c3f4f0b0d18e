// Generalized ODT remeshing, paper Sec. 4.3 (see odt_remesh.hpp).
#include "geometry/processing/odt_remesh.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/equilibrium/power_diagram.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/polygon.hpp"
#include "geometry/triangulation/mesh_topology.hpp"
#include "geometry/triangulation/point_location.hpp"

namespace vaultgraph::geometry {

namespace {

double face_area(const VertexData<Point2>& p, const Face& f) {
  const Point2 a = p[f[0]], b = p[f[1]], c = p[f[2]];
  return 0.5 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
}

VertexData<double> one_ring_third(const VertexData<Point2>& p, const std::vector<Face>& faces) {
  VertexData<double> A(p.size(), 0.0);
  for (const Face& f : faces) {
    const double a = std::abs(face_area(p, f)) / 3;
    for (int v : f)
      A[v] += a;
  }
  return A;
}

// The domain's loops with collinear (straight-edge) vertices dropped: the same region, and
// O(#corners) per point-in-polygon test instead of O(#boundary vertices).
std::vector<std::vector<Point2>> domain_corners(const PointSet& ps) {
  std::vector<std::vector<Point2>> loops;
  for (const auto& loop : ps.loops) {
    std::vector<Point2> c;
    const int m = int(loop.size());
    for (int k = 0; k < m; ++k) {
      const Point2 a = ps.points[loop[(k + m - 1) % m]], b = ps.points[loop[k]],
                   d = ps.points[loop[(k + 1) % m]];
      const Point2 u = b - a, v = d - b;
      if (std::abs(u.x() * v.y() - u.y() * v.x()) > 1e-12 * u.norm() * v.norm() || u.dot(v) < 0)
        c.push_back(b);
    }
    loops.push_back(std::move(c));
  }
  return loops;
}

bool inside_domain(const std::vector<std::vector<Point2>>& loops, const Point2& q) {
  for (std::size_t l = 0; l < loops.size(); ++l) {
    const bool in = point_in_polygon(q, loops[l]);
    if (l == 0 && !in) return false;
    if (l > 0 && in) return false;
  }
  return true;
}

}  // namespace

namespace {
// Q with its eigenvalues clamped to >= 1e-2 of the largest; identity when Q is not finite or
// has no positive eigenvalue.
Eigen::Matrix2d convexified(const Eigen::Matrix2d& Q) {
  // eigenvalues of the symmetric 2 x 2: (tr -+ sqrt(tr^2 - 4 det)) / 2; Q itself when they
  // already satisfy the clamp (the common case: no eigenvectors needed)
  const double tr = Q(0, 0) + Q(1, 1), det = Q(0, 0) * Q(1, 1) - Q(0, 1) * Q(0, 1);
  const double disc = std::sqrt(std::max(0.0, 0.25 * tr * tr - det));
  if (0.5 * tr - disc >= 1e-2 * (0.5 * tr + disc) && tr > 0 && std::isfinite(tr + det)) return Q;
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix2d> es;
  es.computeDirect(Q);
  Eigen::Vector2d ev = es.eigenvalues();
  if (!(ev[1] > 0) || !Q.allFinite()) return Eigen::Matrix2d::Identity();
  ev[0] = std::max(ev[0], 1e-2 * ev[1]);
  return es.eigenvectors() * ev.asDiagonal() * es.eigenvectors().transpose();
}

// Hessian of Phi_0 around p_i: least-squares fit of c + g.q + q^T Q q / 2 at p_i and its
// neighbours (q = p_k - p_i), from phi = Phi_0 at every point. Eigenvalues clamped to >= 1e-2
// of the largest; identity when the fit is not possible or not convex. Fixed-capacity
// matrices (rings of up to 31 neighbours; larger ones use heap storage): no allocation.
template <class Mat, class Vec>
Eigen::Matrix2d local_hessian(const VertexData<Point2>& p, const VertexData<double>& phi, int i,
                              const int* ring, int degree) {
  const int m = degree + 1;
  if (m < 6) return Eigen::Matrix2d::Identity();
  Mat M(m, 6);
  Vec b(m);
  double scale = 0;
  for (int k = 1; k < m; ++k)
    scale = std::max(scale, (p[ring[k - 1]] - p[i]).norm());
  for (int k = 0; k < m; ++k) {
    const int v = k == 0 ? i : ring[k - 1];
    const Point2 q = (p[v] - p[i]) / scale;
    M.row(k) << 1, q.x(), q.y(), 0.5 * q.x() * q.x(), q.x() * q.y(), 0.5 * q.y() * q.y();
    b[k] = phi[v];
  }
  // normal equations (6 x 6, fixed size); column-pivoting QR when they are near singular
  const Eigen::Matrix<double, 6, 6> N = M.transpose() * M;
  const Eigen::LDLT<Eigen::Matrix<double, 6, 6>> ldlt(N);
  Eigen::Matrix<double, 6, 1> c;
  if (ldlt.info() == Eigen::Success && ldlt.vectorD().cwiseAbs().minCoeff() > 1e-8 * N.trace())
    c = ldlt.solve(M.transpose() * b);
  else
    c = M.colPivHouseholderQr().solve(b);
  Eigen::Matrix2d Q;
  Q << c[3], c[4], c[4], c[5];
  Q /= scale * scale;
  return convexified(Q);
}

Eigen::Matrix2d local_hessian(const VertexData<Point2>& p, const VertexData<double>& phi, int i,
                              const int* ring, int degree) {
  using Small = Eigen::Matrix<double, Eigen::Dynamic, 6, 0, 32, 6>;
  using SmallVec = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, 32, 1>;
  if (degree + 1 <= 32) return local_hessian<Small, SmallVec>(p, phi, i, ring, degree);
  return local_hessian<Eigen::Matrix<double, Eigen::Dynamic, 6>, Eigen::VectorXd>(p, phi, i, ring,
                                                                                  degree);
}

double min_face_area(const Triangulation& t) {
  double m = std::numeric_limits<double>::infinity();
  for (const Face& f : t.faces)
    m = std::min(m, face_area(t.points, f));
  return m;
}

// Phi_0 at the points; with its gradient and Hessian when the potential has a jet (then
// the proposal needs no further evaluation and no one-ring fit)
struct PhiSamples {
  VertexData<double> value;
  VertexData<Point2> gradient;           // empty: phi0.grad
  std::vector<Eigen::Matrix2d> hessian;  // empty: the one-ring fit
};

PhiSamples phi_at(const VertexData<Point2>& p, const StressPotential& phi0) {
  PhiSamples s;
  s.value.resize(p.size());
  if (!phi0.jet) {
    for (std::size_t i = 0; i < p.size(); ++i)
      s.value[i] = phi0(p[i]);
    return s;
  }
  s.gradient.resize(p.size());
  s.hessian.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Jet2 j = phi0.jet(p[i]);
    s.value[i] = j.value;
    s.gradient[i] = j.gradient;
    s.hessian[i] = j.hessian;
  }
  return s;
}

// Eq. 10 from Phi_0 at the points: w_0 = |p|^2 - 2 Phi_0 (as StressPotential::weight)
VertexData<double> weights_of(const VertexData<Point2>& p, const VertexData<double>& phi) {
  VertexData<double> w(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    w[i] = p[i].squaredNorm() - 2 * phi[i];
  return w;
}

// Eq. 14 with Phi_0 at t.points given (phi)
VertexData<Point2> proposal(const Triangulation& t, const StressPotential& phi0,
                            const PhiSamples& phi, const VertexData<bool>& movable,
                            bool precondition) {
  const auto& p = t.points;
  const int n = static_cast<int>(p.size());
  VertexData<Point2> sum(p.size(), Point2::Zero());
  VertexData<double> area(p.size(), 0.0);
  for (const Face& f : t.faces) {
    const double a = std::abs(face_area(p, f));
    const Point2 c = weighted_circumcenter(p[f[0]], t.weights[f[0]], p[f[1]], t.weights[f[1]],
                                           p[f[2]], t.weights[f[2]]);
    for (int v : f) {
      sum[v] += a * c;
      area[v] += a;
    }
  }
  // one-ring neighbours (CSR): the vertex after v in each of its faces
  std::vector<int> start, ring;
  const bool use_jet_hessian = !phi.hessian.empty();
  if (precondition && !use_jet_hessian) {
    start.assign(n + 1, 0);
    for (const Face& f : t.faces)
      for (int v : f)
        ++start[v + 1];
    for (int i = 0; i < n; ++i)
      start[i + 1] += start[i];
    ring.resize(3 * t.faces.size());
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const Face& f : t.faces)
      for (int k = 0; k < 3; ++k)
        ring[fill[f[k]]++] = f[(k + 1) % 3];
  }
  VertexData<Point2> out = p;
  std::vector<int> two_ring;
  for (int i = 0; i < n; ++i)
    if (movable[i] && area[i] > 0) {
      // Eq. 14, grad w_0 / 2 = p - grad Phi_0
      const Point2 d =
          sum[i] / area[i] - (phi.gradient.empty() ? phi0.grad(p[i]) : phi.gradient[i]);
      if (!precondition) {
        out[i] = p[i] + d;
        continue;
      }
      if (use_jet_hessian) {
        out[i] = p[i] + Point2(convexified(phi.hessian[i]).ldlt().solve(d));
        continue;
      }
      const int* fit = ring.data() + start[i];
      int count = start[i + 1] - start[i];
      // fewer than 5 neighbours (next to the boundary) cannot fix the 6 coefficients: fit on
      // the two-ring instead. (With Q = I there the step is Hess Phi_0 times too long: at
      // 1e5 vertices a degree-4 vertex beside the boundary overshot 10x and oscillated.)
      if (count < 5) {
        two_ring.clear();
        for (int k = start[i]; k < start[i + 1]; ++k)
          for (int j = start[ring[k]]; j < start[ring[k] + 1]; ++j)
            two_ring.push_back(ring[j]);
        two_ring.insert(two_ring.end(), fit, fit + count);
        std::sort(two_ring.begin(), two_ring.end());
        two_ring.erase(std::unique(two_ring.begin(), two_ring.end()), two_ring.end());
        two_ring.erase(std::remove(two_ring.begin(), two_ring.end(), i), two_ring.end());
        fit = two_ring.data();
        count = int(two_ring.size());
      }
      out[i] = p[i] + Point2(local_hessian(p, phi.value, i, fit, count).ldlt().solve(d));
    }
  return out;
}

// Eq. 12 without the integral, with Phi_0 at t.points given
double energy(const Triangulation& t, const VertexData<double>& phi) {
  double E = 0;
  for (const Face& f : t.faces)
    E += std::abs(face_area(t.points, f)) * (phi[f[0]] + phi[f[1]] + phi[f[2]]) / 3;
  return E;
}

}  // namespace

VertexData<Point2> odt_proposal(const Triangulation& t, const StressPotential& phi0,
                                const VertexData<bool>& movable, bool precondition) {
  return proposal(t, phi0, phi_at(t.points, phi0), movable, precondition);
}

double odt_energy(const Triangulation& t, const StressPotential& phi0) {
  return energy(t, phi_at(t.points, phi0).value);
}

OdtResult odt_remesh(const Triangulation& t0, const StressPotential& phi0,
                     const VertexData<double>& F0, const OdtOptions& o) {
  const int n = int(t0.points.size());
  if (int(F0.size()) != n)
    throw GeometryError("odt_remesh: " + std::to_string(F0.size()) + " loads for " +
                        std::to_string(n) + " vertices");
  PointSet ps = point_set_of(t0);
  const std::vector<std::vector<Point2>> corners = domain_corners(ps);
  const VertexData<bool> boundary = ps.boundary_flags();
  VertexData<bool> movable(n);
  for (int i = 0; i < n; ++i)
    movable[i] = !boundary[i];
  Point2 lo = t0.points[0], hi = t0.points[0];
  for (const Point2& q : t0.points) {
    lo = lo.cwiseMin(q);
    hi = hi.cwiseMax(q);
  }
  OdtResult res;
  res.L = (hi - lo).norm();

  // Step (e) set-up: pressure F_i^0 / A(p_i^0) on the initial mesh, piecewise linear.
  const VertexData<double> A0 = one_ring_third(t0.points, t0.faces);
  VertexData<double> pressure(n, 0.0);
  for (int i = 0; i < n; ++i)
    if (A0[i] > 0 && !t0.supported[i]) pressure[i] = F0[i] / A0[i];
  // supported vertices carry no load of their own: their pressure is the mean of their free
  // neighbours' (else the field would fall to 0 towards every support)
  {
    VertexData<double> sum(n, 0.0);
    VertexData<int> cnt(n, 0);
    for (const Face& f : t0.faces)
      for (int k = 0; k < 3; ++k) {
        const int a = f[k], b = f[(k + 1) % 3];
        if (t0.supported[a] && !t0.supported[b]) sum[a] += pressure[b], ++cnt[a];
        if (t0.supported[b] && !t0.supported[a]) sum[b] += pressure[a], ++cnt[b];
      }
    for (int i = 0; i < n; ++i)
      if (t0.supported[i] && cnt[i]) pressure[i] = sum[i] / cnt[i];
  }
  const FaceLocator initial(t0.points, t0.faces);

  const double mean_area = [&] {
    double a = 0;
    for (const Face& f : t0.faces)
      a += std::abs(face_area(t0.points, f));
    return a / double(t0.faces.size());
  }();
  const bool line_search = o.step == OdtStep::line_search;
  const PointSet ps0 = ps;
  // Vertices of unsupported segments (boundary, never moved) keep their input weights: the
  // segment's cells must keep one dual vertex, i.e. Phi_i = (|p_i|^2 - w_i)/2 on one plane
  // a_k x + b_k y + h_k (Sec. 3.4), which an estimated (or any) Phi_0 does not satisfy there.
  std::vector<int> kept;
  for (const BoundarySegment& s : boundary_segments(ps.loops, ps.supported))
    kept.insert(kept.end(), s.vertices.begin(), s.vertices.end());
  auto phi_at_points = [&](const VertexData<Point2>& p) {
    PhiSamples s = phi_at(p, phi0);
    for (int i : kept)
      s.value[i] = 0.5 * (p[i].squaredNorm() - t0.weights[i]);
    return s;
  };
  Triangulation cur;
  // Steps (a)-(d) from the input with the given momentum; true when they stop because no
  // trial step lowers E, before the stopping rule (d) is met, next to a sliver (min_area).
  auto iterate = [&](double momentum) {
    ps = ps0;
    res.log.clear();
    res.converged = false;
    // (b), (c): weights from Phi_0 at the current points, regular triangulation
    PhiSamples phi = phi_at_points(ps.points);  // Phi_0 at the current points
    cur = regular_triangulation(ps, weights_of(ps.points, phi.value));
    double E = energy(cur, phi.value);
    double cur_min = min_face_area(cur);
    res.log.push_back({0, E, 0, 0, 0});
    if (o.on_iteration) o.on_iteration(res.log.back());
    double alpha = 1.0;
    VertexData<Point2> previous;  // the points before the last accepted step (momentum)
    bool full_step = false;       // the last accepted step had alpha = 1
    for (int it = 1; it <= o.max_iterations; ++it) {
      const VertexData<Point2> target =
          proposal(cur, phi0, phi, movable, o.precondition && line_search);  // (a)
      // (d) on the proposed move
      double move = 0;
      for (int i = 0; i < n; ++i)
        if (movable[i])
          move = std::max(move, (target[i] - cur.points[i]).norm() +
                                    std::abs(phi0.weight(target[i]) - cur.weights[i]));
      if (move < o.tolerance * res.L) {
        res.converged = true;
        return false;
      }
      // line search: each vertex's step at most max_step times its shortest one-ring edge
      // (one outlier would otherwise shrink every vertex's step through the common alpha)
      VertexData<Point2> step(n, Point2::Zero());
      for (int i = 0; i < n; ++i)
        step[i] = target[i] - cur.points[i];
      if (line_search && o.max_step > 0) {
        VertexData<double> shortest(n, std::numeric_limits<double>::infinity());
        for (const Face& f : cur.faces)
          for (int k = 0; k < 3; ++k) {
            const int u = f[k], v = f[(k + 1) % 3];
            const double l = (cur.points[u] - cur.points[v]).norm();
            shortest[u] = std::min(shortest[u], l);
            shortest[v] = std::min(shortest[v], l);
          }
        for (int i = 0; i < n; ++i) {
          const double len = step[i].norm(), cap = o.max_step * shortest[i];
          if (len > cap) step[i] *= cap / len;
        }
      }
      // trial steps: (alpha, momentum) first when there is a previous step, then the plain
      // halving line search (alpha, 0), (alpha / 2, 0), ... down to 1/1024
      const double a0 = o.step == OdtStep::plain    ? 1.0
                        : o.step == OdtStep::damped ? o.damping
                                                    : alpha;
      // momentum only after a full step (alpha = 1): a damped step signals a stiff region,
      // where the heavy ball overshoots (restart)
      const bool heavy = line_search && momentum > 0 && !previous.empty() && full_step;
      bool accepted = false;
      for (int trial = heavy ? -1 : 0; !accepted; ++trial) {
        const double a = a0 / double(1 << std::max(trial, 0));
        const double beta = trial < 0 ? momentum : 0.0;
        if (a < 1.0 / 1024) break;
        PointSet next = ps;
        bool ok = true;
        for (int i = 0; i < n && ok; ++i)
          if (movable[i]) {
            next.points[i] = cur.points[i] + a * step[i];
            if (beta > 0) next.points[i] += beta * (cur.points[i] - previous[i]);
            ok = inside_domain(corners, next.points[i]);
          }
        if (!ok) {
          if (!line_search)
            throw GeometryError("odt_remesh: iteration " + std::to_string(it) +
                                " moves a vertex out of the domain (use step line_search)");
          continue;
        }
        PhiSamples phi1 = phi_at_points(next.points);
        Triangulation t1;
        try {
          t1 = regular_triangulation_update(cur, next, weights_of(next.points, phi1.value));
        } catch (const GeometryError&) {
          if (!line_search) throw;
          continue;
        }
        const double E1 = energy(t1, phi1.value);
        if (line_search && !(E1 < E)) continue;
        // sliver guard: no new face below min_area (unless no smaller than the current ones)
        const double min1 = min_face_area(t1);
        if (line_search && min1 < o.min_area * mean_area && min1 < cur_min) continue;
        const int new_edges = t1.faces == cur.faces ? 0 : count_new_edges(cur.faces, t1.faces);
        res.log.push_back({it, E1, move, a, new_edges, beta});
        if (o.on_iteration) o.on_iteration(res.log.back());
        previous = std::move(ps.points);
        cur = std::move(t1);
        ps = std::move(next);
        phi = std::move(phi1);
        E = E1;
        cur_min = min1;
        accepted = true;
        if (line_search) alpha = std::min(1.0, 2 * a);
        full_step = a >= 1.0;
      }
      if (!accepted) {
        res.converged = true;  // no step lowers E: a local minimum to round-off
        return min_face_area(cur) < 2 * o.min_area * mean_area;  // or stuck at the guard
      }
    }
    return false;
  };
  // an accelerated run that stalls at a sliver (a vertex pressed towards the boundary) is
  // repeated without momentum
  if (iterate(line_search ? o.momentum : 0.0) && line_search && o.momentum > 0) iterate(0.0);
  // (e) loads follow the initial pressure field
  const VertexData<double> A = one_ring_third(cur.points, cur.faces);
  res.loads.assign(n, 0.0);
  for (int i = 0; i < n; ++i)
    if (!cur.supported[i]) res.loads[i] = A[i] * initial.interpolate(pressure, cur.points[i]);
  res.triangulation = std::move(cur);
  return res;
}

}  // namespace vaultgraph::geometry
