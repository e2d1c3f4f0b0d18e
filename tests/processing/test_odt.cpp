// ODT remeshing (paper Sec. 4.3, Eqs. 9-14, Remark 2).
#include <algorithm>
#include <catch2/catch.hpp>
#include <cmath>

#include "geometry/equilibrium/height_solve.hpp"
#include "geometry/equilibrium/hodge_star_linear.hpp"
#include "geometry/input/boundary_segments.hpp"
#include "geometry/input/free_edges.hpp"
#include "geometry/processing/odt_remesh.hpp"
#include "setups.hpp"

using namespace vaultgraph::geometry;

namespace {

// Classic ODT (Alliez et al. 2005), written independently: Delaunay triangulation (CGAL, all
// weights 0), then every interior vertex moves to the area-weighted mean of the circumcenters
// of its one-ring triangles.
VertexData<Point2> classic_odt_step(const VertexData<Point2>& p, const VertexData<bool>& movable) {
  const RegularFaces rf = cgal_regular_faces(p, VertexData<double>(p.size(), 0.0));
  VertexData<Point2> sum(p.size(), Point2::Zero());
  VertexData<double> area(p.size(), 0.0);
  for (const Face& f : rf.faces) {
    const Point2 a = p[f[0]], b = p[f[1]], c = p[f[2]];
    const double d = 2 * ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    const Point2 ba = b - a, ca = c - a;
    const Point2 cc = a + Point2(ca.y() * ba.squaredNorm() - ba.y() * ca.squaredNorm(),
                                 ba.x() * ca.squaredNorm() - ca.x() * ba.squaredNorm()) /
                              d;
    const double ar = std::abs(d) / 4;
    for (int v : f) {
      sum[v] += ar * cc;
      area[v] += ar;
    }
  }
  VertexData<Point2> out = p;
  for (std::size_t i = 0; i < p.size(); ++i)
    if (movable[i]) out[i] = sum[i] / area[i];
  return out;
}

// The estimate tests' set-up: a jittered 17 x 17 grid of [0, 2]^2 with the weights of the
// quadratic Phi = (x-1)^2 + 5(y-1)^2 + (x-1)(y-1) (Eq. 10), triangulated.
struct EstimateSetup {
  PointSet ps;
  Expression e{"(x-1)^2 + 5*(y-1)^2 + (x-1)*(y-1)"};
  Triangulation t;
};
EstimateSetup estimate_setup() {
  EstimateSetup s;
  s.ps = setups::grid(17, 2.0, 3, 0.25);
  s.t = regular_triangulation(s.ps, stress_potential_weights(s.ps.points, s.e));
  return s;
}

}  // namespace

TEST_CASE("odt: Phi0 = (x^2+y^2)/2 is exactly classic ODT (Remark 2)", "[odt]") {
  const PointSet ps = setups::grid(9, 1.0, 4, 0.3);
  const StressPotential phi = analytic_stress_potential(Expression("(x^2 + y^2)/2"));
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  VertexData<bool> movable = ps.boundary_flags();
  for (std::size_t i = 0; i < movable.size(); ++i)
    movable[i] = !movable[i];
  VertexData<Point2> p = ps.points;
  for (int steps = 1; steps <= 5; ++steps) {
    p = classic_odt_step(p, movable);
    OdtOptions o;
    o.step = OdtStep::plain;
    o.max_iterations = steps;
    o.tolerance = 0;
    const OdtResult r = odt_remesh(t, phi, VertexData<double>(ps.size(), 0.0), o);
    REQUIRE(int(r.log.size()) == steps + 1);
    for (std::size_t i = 0; i < p.size(); ++i) {
      CHECK(r.triangulation.points[i].x() == Approx(p[i].x()).margin(1e-8));
      CHECK(r.triangulation.points[i].y() == Approx(p[i].y()).margin(1e-8));
      CHECK(std::abs(r.triangulation.weights[i]) < 1e-12);  // w_0 = 0
    }
  }
}

TEST_CASE("odt: an exactly regular grid is a fixed point of Eq. 14", "[odt]") {
  LayoutParams lp;
  lp.nx = lp.ny = 17;
  const PointSet ps = make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
  const Expression e("x^2 + 5*y^2 + x*y");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  const OdtResult r =
      odt_remesh(t, analytic_stress_potential(e), VertexData<double>(ps.size(), 0.0));
  CHECK(r.converged);
  CHECK(r.log.size() == 1);
  CHECK(r.triangulation.points == ps.points);
}

TEST_CASE("odt: the preconditioned step is Newton's even for a vertex with 4 neighbours", "[odt]") {
  // With the connectivity fixed, E (Eq. 12) is (1/3)|Omega_i| Phi_0(p_i) + (linear in p_i), so
  // for a quadratic Phi_0 the Newton target does not depend on where p_i starts. A vertex
  // beside the boundary with 4 neighbours cannot fit the 6 coefficients of Hess Phi_0 on its
  // one-ring; with Q = I its target would move by (I - Q) delta.
  LayoutParams lp;
  lp.nx = lp.ny = 6;  // spacing 0.2 on [0, 1]^2
  PointSet ps = make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  const int k = ps.size();
  ps.points.push_back(Point2(0.99, 0.5));  // inside the cell [0.8, 1] x [0.4, 0.6]
  ps.supported.push_back(false);
  ps.support_z.push_back(0.0);
  const Expression e("x^2 + 5*y^2 + x*y");
  const StressPotential phi = analytic_stress_potential(e);
  VertexData<bool> movable = ps.boundary_flags();
  for (std::size_t i = 0; i < movable.size(); ++i)
    movable[i] = !movable[i];
  auto target_of_k = [&](const Point2& at, std::vector<Face>* faces) {
    PointSet q = ps;
    q.points[k] = at;
    const Triangulation t = regular_triangulation(q, stress_potential_weights(q.points, e));
    *faces = t.faces;
    int degree = 0;
    for (const Face& f : t.faces)
      degree += int(std::count(f.begin(), f.end(), k));
    CHECK(degree == 4);
    return odt_proposal(t, phi, movable, true)[k];
  };
  std::vector<Face> f0, f1;
  const Point2 a = target_of_k(ps.points[k], &f0);
  const Point2 b = target_of_k(ps.points[k] + Point2(-0.004, 0.01), &f1);
  REQUIRE(f0 == f1);  // same connectivity: one quadratic E
  CHECK((a - b).norm() < 1e-9);
  // and it is a proposal that moves (the test is not vacuous)
  CHECK((a - ps.points[k]).norm() > 1e-3);
}

TEST_CASE("odt: Fig. 6 set-up, E decreases monotonically, mean force density drops >= 20% (15%)",
          "[odt]") {
  const PointSet ps = [] {
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = 17;
    lp.jitter = 0.25;
    lp.seed = 11;
    return make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
  }();
  const Expression e("x^2 + 5*y^2 + x*y");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  const PowerDiagram d0 = power_dual(t);
  const double r0 = setups::mean_interior(hodge_star(d0), d0);
  for (bool analytic : {true, false}) {
    const StressPotential phi =
        analytic ? analytic_stress_potential(e) : butterfly_stress_potential(t, 2);
    const OdtResult r = odt_remesh(t, phi, loads_per_cell_area(d0, 1.0));
    INFO((analytic ? "analytic" : "butterfly") << ": " << r.log.size() - 1 << " iterations");
    CHECK(r.converged);
    for (std::size_t k = 1; k < r.log.size(); ++k)
      CHECK(r.log[k].energy < r.log[k - 1].energy);
    const PowerDiagram d1 = power_dual(r.triangulation);
    CHECK(r.triangulation.hidden.empty());  // Sec. 4.3 (c): no hidden points
    const double r1 = setups::mean_interior(hodge_star(d1), d1);
    CHECK(r1 < (analytic ? 0.8 : 0.85) * r0);
    // the remeshed surface still solves (compression only)
    const EdgeData<double> star = hodge_star(d1);
    for (int k = 0; k < d1.topology.num_edges(); ++k)
      if (!d1.topology.is_boundary_edge(k)) CHECK(star[k] >= -1e-9);
  }
}

TEST_CASE("odt: step (e) keeps a constant pressure field", "[odt]") {
  const PointSet ps = setups::grid(9, 1.0, 2, 0.3);
  const StressPotential phi = analytic_stress_potential(Expression("x^2 + 2*y^2"));
  const Triangulation t =
      regular_triangulation(ps, stress_potential_weights(ps.points, Expression("x^2 + 2*y^2")));
  // F0 = 2 x (one-ring area / 3): pressure 2 everywhere
  VertexData<double> F0(ps.size(), 0.0), A(ps.size(), 0.0);
  for (const Face& f : t.faces) {
    const Point2 a = t.points[f[0]], b = t.points[f[1]], c = t.points[f[2]];
    const double ar = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    for (int v : f)
      A[v] += ar / 3;
  }
  for (int i = 0; i < ps.size(); ++i)
    F0[i] = ps.supported[i] ? 0.0 : 2 * A[i];
  const OdtResult r = odt_remesh(t, phi, F0);
  VertexData<double> A1(ps.size(), 0.0);
  for (const Face& f : r.triangulation.faces) {
    const auto& p = r.triangulation.points;
    const Point2 a = p[f[0]], b = p[f[1]], c = p[f[2]];
    const double ar = 0.5 * std::abs((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x());
    for (int v : f)
      A1[v] += ar / 3;
  }
  for (int i = 0; i < ps.size(); ++i)
    if (!ps.supported[i]) CHECK(r.loads[i] == Approx(2 * A1[i]).epsilon(1e-9));
}

TEST_CASE("odt: bad inputs give clear errors", "[odt]") {
  const PointSet ps = setups::grid(5, 1.0, 2);
  const Triangulation t = regular_triangulation(ps, VertexData<double>(ps.size(), 0.0));
  CHECK_THROWS_WITH(
      odt_remesh(t, analytic_stress_potential(Expression("x^2")), VertexData<double>(2, 0.0)),
      Catch::Contains("2 loads for 25 vertices"));
}

TEST_CASE("odt: the butterfly estimate is close to Phi_i at the vertices and to Phi between them",
          "[odt]") {
  const EstimateSetup es = estimate_setup();
  const PointSet& ps = es.ps;
  const Expression& e = es.e;
  const Triangulation& t = es.t;
  const StressPotential lin = butterfly_stress_potential(t, 2, ButterflyEvaluation::linear);
  const StressPotential mls = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls);
  const VertexData<double> Phi = lifted_heights(t.points, t.weights);
  double worst_lin = 0, worst_mls = 0;
  const auto boundary = ps.boundary_flags();
  for (int i = 0; i < ps.size(); ++i) {
    if (boundary[i]) continue;
    worst_lin = std::max(worst_lin, std::abs(lin(t.points[i]) - Phi[i]));
    worst_mls = std::max(worst_mls, std::abs(mls(t.points[i]) - Phi[i]));
  }
  INFO("linear " << worst_lin << ", mls " << worst_mls);
  // not exact: butterfly moves the new vertices in xy too, and on a jittered mesh the
  // subdivided xy projection folds slightly, so point location may pick an overlapping face
  CHECK(worst_lin < 1e-2);
  CHECK(worst_mls < 1e-2);  // Phi ranges over [0, 7]; h = 0.125
  // between the vertices both are within the interpolation error of the smooth Phi
  for (double x = 0.3; x < 1.7; x += 0.1)
    for (double y = 0.3; y < 1.7; y += 0.1) {
      // h^2/8 |Hess| ~ 0.02: the PL error of the input itself
      CHECK(std::abs(mls(Point2(x, y)) - e(x, y)) < 0.05);
      CHECK(std::abs(lin(Point2(x, y)) - e(x, y)) < 0.05);
    }
}

TEST_CASE(
    "odt: the remeshed triangulation is exactly the from-scratch regular triangulation of its "
    "points and weights (the trial steps re-triangulate warm, by flips)",
    "[odt]") {
  const Expression e("x^2 + 5*y^2 + x*y");
  for (std::uint64_t seed : {11, 3}) {
    const PointSet ps = setups::grid(13, 2.0, seed, 0.25);
    const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
    OdtOptions o;
    o.max_iterations = 20;
    const OdtResult r =
        odt_remesh(t, analytic_stress_potential(e), VertexData<double>(ps.size(), 0.0), o);
    int flips = 0;
    for (const auto& L : r.log)
      flips += L.flips;
    CHECK(flips > 0);
    const Triangulation scratch =
        regular_triangulation(point_set_of(r.triangulation), r.triangulation.weights);
    CHECK(scratch.faces == r.triangulation.faces);
    CHECK(scratch.hidden == r.triangulation.hidden);
  }
  // a holed domain: the constrained Delaunay + flips path
  Domain dom = Domain::rectangle(-1, -1, 1, 1);
  dom.holes.push_back({{-0.6, -0.25}, {-0.25, -0.25}, {-0.25, 0.25}, {-0.6, 0.25}});
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.jitter = 0.1;
  lp.seed = 7;
  lp.nx = lp.ny = 15;
  const PointSet ps = make_point_set(dom, lp);
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  OdtOptions o;
  o.max_iterations = 20;
  const OdtResult r =
      odt_remesh(t, analytic_stress_potential(e), VertexData<double>(ps.size(), 0.0), o);
  const Triangulation scratch =
      regular_triangulation(point_set_of(r.triangulation), r.triangulation.weights);
  CHECK(scratch.faces == r.triangulation.faces);
  CHECK(scratch.hidden == r.triangulation.hidden);
}

TEST_CASE(
    "odt: with momentum the line search meets the stopping rule in under half the iterations "
    "of the plain one (or of its 300-iteration cap), E still monotone",
    "[odt]") {
  LayoutParams lp;  // the Fig. 6 set-up
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 17;
  lp.jitter = 0.25;
  lp.seed = 11;
  const PointSet ps = make_point_set(Domain::rectangle(-1, -1, 1, 1), lp);
  const Expression e("x^2 + 5*y^2 + x*y");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  const PowerDiagram d0 = power_dual(t);
  const double r0 = setups::mean_interior(hodge_star(d0), d0);
  std::size_t iterations[2];
  for (int k = 0; k < 2; ++k) {
    OdtOptions o;
    o.momentum = k == 0 ? 0.0 : 0.7;
    const OdtResult r =
        odt_remesh(t, analytic_stress_potential(e), VertexData<double>(ps.size(), 0.0), o);
    INFO("momentum " << o.momentum << ": " << r.log.size() - 1 << " iterations");
    if (k == 1) CHECK(r.converged);
    for (std::size_t j = 1; j < r.log.size(); ++j)
      CHECK(r.log[j].energy < r.log[j - 1].energy);
    bool used = false;
    for (const auto& L : r.log)
      used = used || L.momentum > 0;
    CHECK(used == (k == 1));
    const PowerDiagram d1 = power_dual(r.triangulation);
    CHECK(setups::mean_interior(hodge_star(d1), d1) < 0.8 * r0);
    iterations[k] = r.log.size() - 1;
  }
  CHECK(2 * iterations[1] < iterations[0]);
}

TEST_CASE("odt: the tabulated estimate is a C1 function whose jet is its own derivatives",
          "[odt]") {
  const EstimateSetup es = estimate_setup();
  const Expression& e = es.e;
  const Triangulation& t = es.t;
  const StressPotential tab = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls);
  const StressPotential direct = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls_direct);
  const StressPotential lin = butterfly_stress_potential(t, 2, ButterflyEvaluation::linear);
  REQUIRE(tab.jet);
  REQUIRE_FALSE(direct.jet);
  Uniform01 rng(9);
  int hessian_mismatches = 0;  // samples within 1e-5 of a cell edge (~1e-4 of them)
  double err_tab = 0, err_direct = 0, gerr_tab = 0, gerr_direct = 0, gmean_tab = 0,
         gmean_direct = 0, gmean_lin = 0;
  for (int k = 0; k < 500; ++k) {
    const Point2 q(rng(0.3, 1.7), rng(0.3, 1.7));
    const Jet2 j = tab.jet(q);
    // the jet's gradient and Hessian are derivatives of the value it reports (central
    // differences; h^2-accurate, the Hessian inside a cell)
    const double h = 1e-5;
    const Point2 ex(h, 0), ey(0, h);
    CHECK(j.value == tab(q));
    CHECK(std::abs((tab(q + ex) - tab(q - ex)) / (2 * h) - j.gradient.x()) < 1e-5);
    CHECK(std::abs((tab(q + ey) - tab(q - ey)) / (2 * h) - j.gradient.y()) < 1e-5);
    const Point2 gx = (tab.jet(q + ex).gradient - tab.jet(q - ex).gradient) / (2 * h);
    const Point2 gy = (tab.jet(q + ey).gradient - tab.jet(q - ey).gradient) / (2 * h);
    if ((gx - j.hessian.col(0)).norm() > 1e-3 || (gy - j.hessian.col(1)).norm() > 1e-3) {
      // only across a cell boundary may the Hessian jump: then the two one-sided ones differ
      ++hessian_mismatches;
      CHECK((tab.jet(q + ex).hessian - tab.jet(q - ex).hessian).norm() +
                (tab.jet(q + ey).hessian - tab.jet(q - ey).hessian).norm() >
            1e-6);
    }
    // against the true Phi: the tabulated estimate is as close as the direct fit
    const Point2 ge(2 * (q.x() - 1) + (q.y() - 1), 10 * (q.y() - 1) + (q.x() - 1));
    err_tab = std::max(err_tab, std::abs(j.value - e(q.x(), q.y())));
    err_direct = std::max(err_direct, std::abs(direct(q) - e(q.x(), q.y())));
    gerr_tab = std::max(gerr_tab, (j.gradient - ge).norm());
    gerr_direct = std::max(gerr_direct, (direct.grad(q) - ge).norm());
    gmean_tab += (j.gradient - ge).norm() / 500;
    gmean_direct += (direct.grad(q) - ge).norm() / 500;
    gmean_lin += (lin.grad(q) - ge).norm() / 500;
  }
  INFO("max |Phi_0 - Phi|: tabulated "
       << err_tab << ", direct " << err_direct << "; max |grad error|: " << gerr_tab << ", "
       << gerr_direct << "; mean " << gmean_tab << ", " << gmean_direct << " (linear: " << gmean_lin
       << ")");
  // h^2 |Hess| / 8 ~ 0.02 is the input's own PL error; |Hess| h / 2 ~ 0.6 its gradient's
  CHECK(hessian_mismatches <= 5);
  CHECK(err_tab < 0.03);
  CHECK(err_tab < 2 * err_direct);
  CHECK(gerr_tab < 0.3);
  // the fit's slope is smoother than the interpolant's derivative: about 2x the direct
  // fit's gradient error on average, a fraction of the piecewise-linear estimate's
  CHECK(gmean_tab < 2.5 * gmean_direct);
  CHECK(gmean_tab < 0.5 * gmean_lin);
}

TEST_CASE("odt: without subdivision the tabulated estimate reproduces a quadratic Phi exactly",
          "[odt]") {
  // levels = 0: the sites are the vertices with the exact Phi_i of Eq. 9; a weighted
  // least-squares quadratic through samples of a quadratic is that quadratic, and bicubic
  // Hermite patches reproduce it from its exact nodal data, inside the domain and beyond
  const PointSet ps = setups::grid(9, 2.0, 5, 0.3);
  const Expression e("0.3 + (x-1)^2 + 5*(y-1)^2 + (x-1)*(y-1) - 0.2*x");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  const StressPotential tab = butterfly_stress_potential(t, 0, ButterflyEvaluation::mls);
  Eigen::Matrix2d H;
  H << 2, 1, 1, 10;
  for (double x = -0.2; x <= 2.2; x += 0.1)
    for (double y = -0.2; y <= 2.2; y += 0.1) {
      const Jet2 j = tab.jet(Point2(x, y));
      CHECK(j.value == Approx(e(x, y)).margin(1e-9));
      CHECK((j.gradient - Point2(2 * (x - 1) + (y - 1) - 0.2, 10 * (y - 1) + (x - 1))).norm() <
            1e-8);
      CHECK((j.hessian - H).norm() < 1e-6);
    }
}

TEST_CASE("odt: the tabulated estimate of a thin mesh in a large bounding box", "[odt]") {
  // a strip 1.4 wide (0.99 across) along the diagonal of [0, 40]^2, h = 0.1: of the ~400,000
  // grid nodes over the bounding box only those near the mesh are fitted; the others are
  // never interpolated, and a point beyond the mesh gets the fit itself
  Domain dom;
  dom.outer = {Point2(0, 0),   Point2(1.4, 0),   Point2(40, 38.6),
               Point2(40, 40), Point2(38.6, 40), Point2(0, 1.4)};
  LayoutParams lp;
  lp.layout = Layout::jittered_grid;
  lp.nx = lp.ny = 401;
  lp.seed = 4;
  lp.jitter = 0.2;
  const PointSet ps = make_point_set(dom, lp);
  const Expression e("0.5*(x^2 + y^2) + 0.1*x*y");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  const StressPotential tab = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls);
  const StressPotential direct = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls_direct);
  REQUIRE(tab.jet);
  // inside the strip, away from its sides and ends (near them both fits extrapolate)
  double worst = 0;
  int compared = 0;
  for (int i = 0; i < ps.size(); ++i) {
    const Point2& q = t.points[i];
    if (std::abs(q.x() - q.y()) > 0.5 || q.x() + q.y() < 4 || q.x() + q.y() > 76) continue;
    worst = std::max(worst, std::abs(tab(q) - direct(q)) / (1 + std::abs(direct(q))));
    ++compared;
  }
  INFO(ps.size() << " vertices, " << compared << " compared: max relative |tabulated - direct| "
                 << worst);
  CHECK(compared > 1000);
  CHECK(worst < 1e-3);
  for (const Point2& far : {Point2(35, 5), Point2(2, 30), Point2(-3, -3)})
    CHECK(std::isfinite(tab(far)));
}

TEST_CASE("odt: a tiny mesh in a huge bounding box is estimated without a grid", "[odt]") {
  // an 11 x 11 cluster in [0, 1]^2 inside a triangle of side 10,000: the grid would need
  // ~1e10 nodes, so the fit runs per point (the same function as `mls_direct`)
  PointSet ps;
  ps.points = {Point2(-5000, -5000), Point2(5000, -5000), Point2(0, 5000)};
  for (int j = 0; j <= 10; ++j)
    for (int i = 0; i <= 10; ++i)
      ps.points.emplace_back(0.1 * i + 0.013 * ((i * 7 + j * 3) % 5), 0.1 * j);
  ps.loops = {{0, 1, 2}};
  ps.supported = ps.boundary_flags();
  ps.support_z.assign(ps.size(), 0.0);
  const Expression e("0.5*(x^2 + y^2)");
  const Triangulation t = regular_triangulation(ps, stress_potential_weights(ps.points, e));
  const StressPotential est = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls);
  const StressPotential direct = butterfly_stress_potential(t, 2, ButterflyEvaluation::mls_direct);
  INFO(est.description);
  CHECK(est.description.find("the grid would be too large") != std::string::npos);
  CHECK_FALSE(est.jet);
  for (int i = 3; i < ps.size(); i += 11)
    CHECK(est(ps.points[i]) == direct(ps.points[i]));
}

TEST_CASE(
    "odt: an unsupported segment keeps one dual vertex through ODT with the estimated Phi0, "
    "and the next PowerDual and HeightSolve succeed (issue 13)",
    "[odt]") {
  const setups::Fig10 f = setups::fig10(17);
  const PowerDiagram d0 = power_dual(f.t);
  REQUIRE(d0.segments.size() == 1);
  OdtOptions o;
  o.max_iterations = 40;
  const OdtResult r =
      odt_remesh(f.t, butterfly_stress_potential(f.t, 2), loads_per_cell_area(d0, 1.0), o);
  REQUIRE(r.log.size() > 1);  // the vertices did move
  const PowerDiagram d1 = power_dual(r.triangulation);
  REQUIRE(d1.segments.size() == 1);
  // the segment's bisectors meet at one point (Sec. 3.4), to round-off of the domain's size
  CHECK(d1.segments[0].residual < 1e-9);
  const ThrustNetwork net = solve_heights(d1, hodge_star(d1), r.loads);
  for (const auto& v : net.vertices)
    CHECK(std::isfinite(v.z()));
}

TEST_CASE(
    "odt: on the issue's 101 x 101 oculus plan (unsupported rim) no interior vertex is pressed "
    "onto a supported edge and the largest force density does not jump (issue 13)",
    "[odt]") {
  PointSet ps = setups::oculus(101);
  bow_unsupported_edges(ps);
  const Triangulation t =
      regular_triangulation(ps, close_segments(ps, VertexData<double>(ps.size(), 0.0)));
  const PowerDiagram d0 = power_dual(t);
  const OdtResult r =
      odt_remesh(t, butterfly_stress_potential(t, 2), loads_per_cell_area(d0, 1.0), OdtOptions{});
  const PowerDiagram d1 = power_dual(r.triangulation);
  const EdgeData<double> r0 = hodge_star(d0), r1 = hodge_star(d1);
  const double max0 = *std::max_element(r0.begin(), r0.end());
  const double max1 = *std::max_element(r1.begin(), r1.end());
  INFO("max force density " << max0 << " -> " << max1);
  CHECK(max1 <= 2 * max0);
  // the distance of every interior vertex from the square's (supported) sides: at least a
  // tenth of the lattice spacing 0.08
  const VertexData<bool> boundary = ps.boundary_flags();
  double closest = 1e300;
  for (int i = 0; i < ps.size(); ++i)
    if (!boundary[i]) {
      const Point2& p = r.triangulation.points[i];
      closest = std::min({closest, 4 - std::abs(p.x()), 4 - std::abs(p.y())});
    }
  CHECK(closest >= 0.008);
}
