// Eq. 15 weight editing (see qp_edit.hpp).
#include "geometry/processing/qp_edit.hpp"

#include <cmath>
#include <cstdio>
#include <limits>

#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/triangulation/point_location.hpp"

namespace vaultgraph::geometry {

using Vec = Eigen::VectorXd;
using SpMat = Eigen::SparseMatrix<double>;

struct QpEditor::Impl {
  const PowerDiagram* d = nullptr;
  QpEditOptions opt;
  int n = 0, K = 0, rows_edges = 0;
  HodgeStarLinear hs;
  SpMat A;
  Vec l, u;
  std::vector<double> h_hat, seg_a, seg_b;
  std::vector<int> hidden_rows;  // hidden vertex per row after the edge rows
  int first_hidden_row = 0, first_segment_row = 0, first_fixed_row = 0;
  std::unique_ptr<QpSolver> solver;
  std::vector<signed char> warm;
  bool has_warm = false;
};

QpEditor::QpEditor(const PowerDiagram& d, const QpEditOptions& o)
    : impl_(std::make_unique<Impl>()) {
  Impl& I = *impl_;
  I.d = &d;
  I.opt = o;
  const auto& t = d.triangulation;
  const auto& p = t.points;
  I.n = int(p.size());
  I.K = int(d.segments.size());
  if (!o.fixed.empty() && int(o.fixed.size()) != I.n)
    throw GeometryError("qp_edit: " + std::to_string(o.fixed.size()) + " fixed flags for " +
                        std::to_string(I.n) + " vertices");
  const double inf = std::numeric_limits<double>::infinity();
  I.hs = hodge_star_linear(p, d.topology);
  std::vector<Eigen::Triplet<double>> trip;
  std::vector<double> l, u;
  for (int r = 0; r < I.hs.A.rows(); ++r) {
    l.push_back(o.epsilon - I.hs.c0[r]);
    u.push_back(inf);
  }
  for (int j = 0; j < I.hs.A.outerSize(); ++j)
    for (SpMat::InnerIterator it(I.hs.A, j); it; ++it)
      trip.emplace_back(int(it.row()), j, it.value());
  I.rows_edges = int(l.size());
  int row = I.rows_edges;
  // hidden vertices stay above the lifted triangle containing them:
  // Phi_v - sum_k b_k Phi_k >= 0 with Phi = (|p|^2 - w)/2
  I.first_hidden_row = row;
  if (!t.hidden.empty()) {
    const FaceLocator loc(p, t.faces);
    for (int v : t.hidden) {
      const auto hit = loc.locate(p[v], true);
      if (hit.face < 0) continue;
      const Face& f = loc.faces()[hit.face];
      double rhs = -0.5 * p[v].squaredNorm();
      trip.emplace_back(row, v, -0.5);
      for (int k = 0; k < 3; ++k) {
        trip.emplace_back(row, f[k], 0.5 * hit.bary[k]);
        rhs += 0.5 * hit.bary[k] * p[f[k]].squaredNorm();
      }
      l.push_back(rhs);
      u.push_back(inf);
      I.hidden_rows.push_back(v);
      ++row;
    }
  }
  I.first_segment_row = row;
  // segment planes: -w_i/2 - h_k = a_k x_i + b_k y_i - |p_i|^2/2
  for (int k = 0; k < I.K; ++k) {
    const SegmentTuple& s = d.segments[k];
    double a = s.a, b = s.b;
    for (const SegmentTarget& st : o.segments) {
      if (st.segment < 0 || st.segment >= I.K)
        throw GeometryError("qp_edit: segment " + std::to_string(st.segment) + " does not exist (" +
                            std::to_string(I.K) + " segments)");
      if (st.segment == k) {
        a = st.a;
        b = st.b;
      }
    }
    I.h_hat.push_back(s.h);
    I.seg_a.push_back(a);
    I.seg_b.push_back(b);
    for (int v : s.vertices) {
      // every vertex, supported ends included, lies on the plane (adjacent segments sharing
      // a supported end thereby share h_k, Sec. 3.4)
      trip.emplace_back(row, v, -0.5);
      trip.emplace_back(row, I.n + k, -1.0);
      const double rhs = a * p[v].x() + b * p[v].y() - 0.5 * p[v].squaredNorm();
      l.push_back(rhs);
      u.push_back(rhs);
      ++row;
    }
    if (!o.free_offsets) {
      trip.emplace_back(row, I.n + k, 1.0);
      l.push_back(s.h);
      u.push_back(s.h);
      ++row;
    }
  }
  I.first_fixed_row = row;
  // fixed weights: placeholders, values set per solve
  if (!o.fixed.empty())
    for (int i = 0; i < I.n; ++i)
      if (o.fixed[i]) {
        trip.emplace_back(row, i, 1.0);
        l.push_back(0);
        u.push_back(0);
        ++row;
      }
  I.A.resize(row, I.n + I.K);
  I.A.setFromTriplets(trip.begin(), trip.end());
  I.l = Eigen::Map<Vec>(l.data(), Eigen::Index(l.size()));
  I.u = Eigen::Map<Vec>(u.data(), Eigen::Index(u.size()));
  SpMat P(I.n + I.K, I.n + I.K);
  P.setIdentity();
  P *= 2.0;
  I.solver = std::make_unique<QpSolver>(P, I.A, o.qp);
}

QpEditor::~QpEditor() = default;

QpEditResult QpEditor::solve(const VertexData<double>& w_hat) {
  Impl& I = *impl_;
  const auto& t = I.d->triangulation;
  if (int(w_hat.size()) != I.n)
    throw GeometryError("qp_edit: " + std::to_string(w_hat.size()) + " desired weights for " +
                        std::to_string(I.n) + " vertices");
  for (int i = 0; i < I.n; ++i)
    if (!std::isfinite(w_hat[i]))
      throw GeometryError("qp_edit: desired weight " + std::to_string(i) + " is not finite");
  Vec q(I.n + I.K);
  for (int i = 0; i < I.n; ++i)
    q[i] = -2 * w_hat[i];
  for (int k = 0; k < I.K; ++k)
    q[I.n + k] = -2 * I.h_hat[k];
  Vec l = I.l, u = I.u;
  if (!I.opt.fixed.empty()) {
    int row = int(I.A.rows());
    for (int i = I.n - 1; i >= 0; --i)
      if (I.opt.fixed[i]) {
        --row;
        l[row] = u[row] = w_hat[i];
      }
  }
  QpSolution s = I.solver->solve(q, l, u, I.has_warm && I.opt.warm_start ? &I.warm : nullptr);
  if (s.status == QpStatus::infeasible) {
    std::string what = "*1_e >= " + std::to_string(I.opt.epsilon) + " on every interior edge";
    if (I.K) what += ", the segment planes";
    if (!I.opt.fixed.empty()) what += ", the fixed weights";
    std::string cert;
    if (s.farkas.size()) {
      // which kinds of rows the Farkas certificate combines
      int edges = 0, hidden = 0, segments = 0, fixed = 0;
      for (int row = 0; row < int(s.farkas.size()); ++row) {
        if (s.farkas[row] == 0) continue;
        if (row < I.rows_edges)
          ++edges;
        else if (row < I.first_segment_row)
          ++hidden;
        else if (row < I.first_fixed_row)
          ++segments;
        else
          ++fixed;
      }
      cert = " (Farkas certificate: a combination of " + std::to_string(edges) + " edge rows";
      if (hidden) cert += ", " + std::to_string(hidden) + " hidden-vertex rows";
      if (segments) cert += ", " + std::to_string(segments) + " segment-plane rows";
      if (fixed) cert += ", " + std::to_string(fixed) + " fixed weights";
      char buf[64];
      std::snprintf(buf, sizeof buf, "; margin %.3g)", s.farkas_margin);
      cert += buf;
    }
    throw GeometryError("qp_edit: infeasible: no weights satisfy " + what +
                        " with this connectivity" + cert);
  }
  if (s.status != QpStatus::solved)
    throw GeometryError("qp_edit: the QP solver did not converge (max violation " +
                        std::to_string(s.max_violation) + ")");
  I.warm = s.active;
  I.has_warm = true;
  QpEditResult r;
  r.triangulation = t;
  for (int i = 0; i < I.n; ++i)
    r.triangulation.weights[i] = s.x[i];
  for (int k = 0; k < I.K; ++k)
    r.h.push_back(s.x[I.n + k]);
  // the segment planes hold exactly (an ADMM fallback meets them only to its tolerance):
  // w_i = |p_i|^2 - 2 (a_k x_i + b_k y_i + h_k)
  for (int k = 0; k < I.K; ++k)
    for (int v : I.d->segments[k].vertices) {
      const Point2& p = t.points[v];
      r.triangulation.weights[v] =
          p.squaredNorm() - 2 * (I.seg_a[k] * p.x() + I.seg_b[k] * p.y() + r.h[k]);
    }
  double scale = 1;
  for (int i = 0; i < I.n; ++i) {
    r.max_change = std::max(r.max_change, std::abs(s.x[i] - w_hat[i]));
    scale = std::max(scale, std::abs(w_hat[i]));
  }
  double hchange = 0;
  for (int k = 0; k < I.K; ++k)
    hchange = std::max(hchange, std::abs(s.x[I.n + k] - I.h_hat[k]));
  r.as_asked = std::max(r.max_change, hchange) <= 1e-9 * scale;
  const Vec star = I.hs.evaluate(r.triangulation.weights);
  r.min_star = star.size() ? star.minCoeff() : 0.0;
  if (r.min_star < I.opt.epsilon - 1e-9) {
    char msg[256];
    std::snprintf(msg, sizeof msg,
                  "qp_edit: the QP solver's solution violates *1 >= eps (min *1 - eps = %.3g, "
                  "method %s, %d variables)",
                  r.min_star - I.opt.epsilon, s.method.c_str(), int(s.x.size()));
    throw GeometryError(msg);
  }
  for (int row = 0; row < I.rows_edges; ++row)
    if (s.active[row] != 0) r.active_edges.push_back(I.d->topology.edges[I.hs.edges[row]]);
  for (std::size_t k = 0; k < I.hidden_rows.size(); ++k)
    r.active_hidden += s.active[I.first_hidden_row + int(k)] != 0;
  r.qp = std::move(s);
  return r;
}

QpEditResult qp_edit(const PowerDiagram& d, const VertexData<double>& w_hat,
                     const QpEditOptions& options) {
  QpEditor e(d, options);
  return e.solve(w_hat);
}

}  // namespace vaultgraph::geometry
