// Regular triangulation: CGAL oracle vs the flip algorithm (invariant 5 of docs/conventions.md),
// hidden vertices, concave and holed domains, bad inputs.
#include <algorithm>
#include <catch2/catch.hpp>
#include <set>

#include "fixtures.hpp"
#include "geometry/io/mesh_io.hpp"
#include "geometry/triangulation/mesh_topology.hpp"

using namespace vaultgraph::geometry;
using namespace fixtures;
using Catch::Matchers::Contains;

static std::vector<Edge> hull_edges(const PointSet& ps) {
  std::vector<Edge> e;
  const auto& L = ps.loops[0];
  for (std::size_t k = 0; k < L.size(); ++k)
    e.push_back({std::min(L[k], L[(k + 1) % L.size()]), std::max(L[k], L[(k + 1) % L.size()])});
  return e;
}

TEST_CASE(
    "triangulation: flips from constrained Delaunay equal CGAL regular (same faces, "
    "same hidden) on convex domains",
    "[geometry][invariant5]") {
  int total_hidden = 0, total_flips = 0;
  for (std::uint64_t seed = 1; seed <= 8; ++seed) {
    const int n = 14;
    const PointSet ps = jittered_square(n, seed);
    const double h = 1.0 / (n - 1);
    const auto w = random_scaled_weights(ps, h, 0.6, 100 + seed);
    const RegularFaces oracle = cgal_regular_faces(ps.points, w);
    const FlipResult flips =
        regular_flips(ps.points, w, constrained_delaunay_faces(ps), hull_edges(ps));
    REQUIRE(flips.nonregular.empty());
    REQUIRE(flips.hidden == oracle.hidden);
    REQUIRE(flips.faces == oracle.faces);
    total_hidden += static_cast<int>(oracle.hidden.size());
    total_flips += flips.flips;
  }
  // the comparison must have exercised both Step 1 and Step 2 of the algorithm
  REQUIRE(total_flips > 0);
  REQUIRE(total_hidden > 0);
}

TEST_CASE("triangulation: flips equal CGAL regular with many hidden vertices",
          "[geometry][invariant5]") {
  const int n = 40;
  const PointSet ps = jittered_square(n, 21);
  const auto w = random_scaled_weights(ps, 1.0 / (n - 1), 3.0, 22);
  const RegularFaces oracle = cgal_regular_faces(ps.points, w);
  const FlipResult flips =
      regular_flips(ps.points, w, constrained_delaunay_faces(ps), hull_edges(ps));
  REQUIRE(oracle.hidden.size() > 100);
  REQUIRE(flips.hidden == oracle.hidden);
  REQUIRE(flips.faces == oracle.faces);
}

TEST_CASE("triangulation: flips from an arbitrary lattice mesh equal CGAL regular",
          "[geometry][invariant5]") {
  const int n = 10;
  LayoutParams lp;
  lp.nx = lp.ny = n;
  const PointSet ps = make_point_set(Domain::rectangle(0, 0, 1, 1), lp);
  // lattice index -> point index
  auto at = [&](int i, int j) {
    for (int k = 0; k < ps.size(); ++k)
      if (std::abs(ps.points[k].x() - i / double(n - 1)) < 1e-12 &&
          std::abs(ps.points[k].y() - j / double(n - 1)) < 1e-12)
        return k;
    return -1;
  };
  std::vector<Face> faces;
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      faces.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1)});
      faces.push_back({at(i, j), at(i + 1, j + 1), at(i, j + 1)});
    }
  const auto w = random_scaled_weights(ps, 1.0 / (n - 1), 0.8, 7);
  const Triangulation t = regular_triangulation(ps, w, faces);
  const RegularFaces oracle = cgal_regular_faces(ps.points, w);
  REQUIRE(t.method == TriangulationMethod::given_mesh_flips);
  REQUIRE(t.flips > 0);
  REQUIRE(t.hidden == oracle.hidden);
  REQUIRE(t.faces == oracle.faces);
}

TEST_CASE("triangulation: hidden vertices are reported and in no face", "[geometry]") {
  const PointSet ps = jittered_square(8, 3);
  auto w = constant_weights(ps.size(), 0.0);
  const auto boundary = ps.boundary_flags();
  int victim = -1;
  for (int i = 0; i < ps.size() && victim < 0; ++i)
    if (!boundary[i]) victim = i;
  w[victim] = -1.0;  // lifted far above the others: hidden
  const Triangulation t = regular_triangulation(ps, w);
  REQUIRE(t.hidden == std::vector<int>{victim});
  for (const auto& f : t.faces)
    for (int v : f)
      REQUIRE(v != victim);
}

TEST_CASE("triangulation: *1 >= 0 on every interior edge after flips on an L-shaped domain",
          "[geometry]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = 17;
    lp.seed = seed;
    const PointSet ps = make_point_set(l_shape(), lp);
    REQUIRE_FALSE(ps.convex);
    const auto w = random_scaled_weights(ps, 2.0 / 16, 0.5, seed);
    const Triangulation t = regular_triangulation(ps, w);
    REQUIRE(t.method == TriangulationMethod::constrained_delaunay_flips);
    REQUIRE(t.nonregular.empty());
    const PowerDiagram d = power_dual(t);
    const auto r = hodge_star(d);
    const auto in = interior_edges(d);
    for (int e = 0; e < d.topology.num_edges(); ++e)
      if (in[e]) REQUIRE(r[e] >= -1e-12);
  }
}

TEST_CASE("triangulation: *1 >= 0 on every interior edge after flips on a domain with a hole",
          "[geometry]") {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    LayoutParams lp;
    lp.layout = Layout::jittered_grid;
    lp.nx = lp.ny = 19;
    lp.seed = seed;
    const PointSet ps = make_point_set(square_with_hole(), lp);
    const auto w = random_scaled_weights(ps, 3.0 / 18, 0.5, seed + 10);
    const Triangulation t = regular_triangulation(ps, w);
    REQUIRE(t.loops.size() == 2);
    REQUIRE(t.nonregular.empty());
    const PowerDiagram d = power_dual(t);
    const auto r = hodge_star(d);
    const auto in = interior_edges(d);
    int checked = 0;
    for (int e = 0; e < d.topology.num_edges(); ++e)
      if (in[e]) {
        REQUIRE(r[e] >= -1e-12);
        ++checked;
      }
    REQUIRE(checked > 100);
  }
}

TEST_CASE("triangulation: output is canonical and deterministic", "[geometry]") {
  const PointSet ps = make_point_set(l_shape(), LayoutParams{});
  const auto w = random_weights(ps.size(), 0.0, 0.001, 5);
  const Triangulation a = regular_triangulation(ps, w), b = regular_triangulation(ps, w);
  REQUIRE(a.faces == b.faces);
  REQUIRE(a.flips == b.flips);
  for (const auto& f : a.faces) {
    REQUIRE(f[0] < f[1]);
    REQUIRE(f[0] < f[2]);
  }
}

TEST_CASE("triangulation: bad inputs are GeometryErrors naming the index", "[geometry]") {
  const PointSet ps = jittered_square(6, 1);
  auto w = constant_weights(ps.size(), 0.0);
  w[4] = std::nan("");
  REQUIRE_THROWS_WITH(regular_triangulation(ps, w), Contains("weight of point 4"));
  w[4] = HUGE_VAL;
  REQUIRE_THROWS_AS(regular_triangulation(ps, w), GeometryError);
  // every interior vertex hidden
  auto low = constant_weights(ps.size(), 0.0);
  const auto boundary = ps.boundary_flags();
  for (int i = 0; i < ps.size(); ++i)
    if (!boundary[i]) low[i] = -10.0;
  REQUIRE_THROWS_WITH(regular_triangulation(ps, low), Contains("every interior vertex is hidden"));
  // explicit points outside their loop
  const std::vector<Point2> p{{0, 0}, {1, 0}, {1, 1}, {0, 1}, {2, 2}};
  PointSet bad = make_point_set(p, {{0, 1, 2, 3}});
  REQUIRE_THROWS_WITH(regular_triangulation(bad, constant_weights(5, 0.0)),
                      Contains("point 4") && Contains("outside the domain"));
}

TEST_CASE("topology: non-manifold and inconsistently oriented edges are errors naming them",
          "[geometry]") {
  REQUIRE_THROWS_WITH(build_topology(5, {{0, 1, 2}, {1, 0, 3}, {0, 1, 4}}),
                      Contains("edge (0, 1) has more than two faces"));
  REQUIRE_THROWS_WITH(build_topology(4, {{0, 1, 2}, {0, 1, 3}}),
                      Contains("edge (0, 1)") && Contains("same orientation"));
  // bow-tie: vertex 0 has two separate fans
  REQUIRE_THROWS_WITH(build_topology(5, {{0, 1, 2}, {0, 3, 4}}), Contains("vertex 0"));
}

TEST_CASE(
    "triangulation: flips on a mesh overlapping itself in xy (Fig. 9) give *1 >= 0 on "
    "every interior edge",
    "[geometry]") {
  // a ramp winding 1.5 times around the origin: (theta, rho) in [0, 3 pi] x [1, 2]
  const int nt = 40, nr = 5;  // nt not divisible by 3: no two vertices coincide in xy
  std::vector<Point2> p;
  for (int k = 0; k <= nt; ++k)
    for (int j = 0; j <= nr; ++j) {
      const double th = 3 * M_PI * k / nt, rho = 1.0 + double(j) / nr;
      p.push_back(rho * Point2(std::cos(th), std::sin(th)));
    }
  auto id = [&](int k, int j) { return k * (nr + 1) + j; };
  std::vector<Face> faces;
  for (int k = 0; k < nt; ++k)
    for (int j = 0; j < nr; ++j) {  // CCW in xy: increasing rho, then increasing theta
      faces.push_back({id(k, j), id(k, j + 1), id(k + 1, j + 1)});
      faces.push_back({id(k, j), id(k + 1, j + 1), id(k + 1, j)});
    }
  MeshData m;
  for (const auto& q : p)
    m.vertices.emplace_back(q.x(), q.y(), 0.0);
  m.faces = faces;
  const PointSet ps = point_set_from_mesh(m);
  const auto w = random_weights(ps.size(), 0.0, 0.01, 3);
  const Triangulation t = regular_triangulation(ps, w, faces);
  REQUIRE(t.flips > 0);
  REQUIRE(t.hidden.empty());
  REQUIRE(t.nonregular.empty());
  const PowerDiagram d = power_dual(t);
  const auto r = hodge_star(d);
  for (int e = 0; e < d.topology.num_edges(); ++e)
    if (!d.topology.is_boundary_edge(e)) REQUIRE(r[e] >= -1e-12);
}

TEST_CASE("triangulation: explicit loops that cross are an error naming the edge", "[geometry]") {
  const std::vector<Point2> p{{0, 0}, {4, 0}, {4, 4}, {0, 4}, {3, 1}, {5, 1}, {5, 2}, {3, 2}};
  const PointSet ps = make_point_set(p, {{0, 1, 2, 3}, {4, 5, 6, 7}});
  REQUIRE_FALSE(ps.convex);
  REQUIRE_THROWS_WITH(regular_triangulation(ps, constant_weights(p.size(), 0.0)),
                      Contains("boundary loop") && Contains("crosses"));
}

TEST_CASE("regular triangulation: the CGAL hull loop equals the boundary loop of the faces",
          "[geometry]") {
  for (std::uint64_t seed : {1u, 2u, 3u}) {
    const PointSet ps = jittered_square(23, seed);
    const auto w = random_weights(ps.size(), 0.0, 1e-4, seed);
    const Triangulation t = regular_triangulation(ps, w);
    REQUIRE(t.method == TriangulationMethod::cgal_regular);
    auto loops = boundary_loops(static_cast<int>(t.points.size()), t.faces);
    REQUIRE(loops.size() == 1);
    auto& L = loops.front();
    std::rotate(L.begin(), std::min_element(L.begin(), L.end()), L.end());
    REQUIRE(t.loops.size() == 1);
    REQUIRE(t.loops.front() == L);
  }
}

TEST_CASE("regular triangulation: duplicate points on the CGAL path are an error naming both",
          "[geometry]") {
  PointSet ps = jittered_square(6, 2);
  REQUIRE(ps.convex);
  std::vector<int> interior;
  for (int i = 0; i < ps.size(); ++i)
    if (!ps.supported[i]) interior.push_back(i);
  REQUIRE(interior.size() >= 3);
  const int a = interior[0], b = interior[2];
  const std::string message =
      "points " + std::to_string(a) + " and " + std::to_string(b) + " are duplicates";
  ps.points[b] = ps.points[a];
  for (double dw : {0.0, 1e-3, -1e-3}) {  // whichever of the two CGAL hides
    auto w = constant_weights(ps.size(), 0.0);
    w[b] = dw;
    REQUIRE_THROWS_WITH(regular_triangulation(ps, w), Contains(message));
  }
}

TEST_CASE("canonical faces: rotated to the smallest index and sorted, as a plain sort gives",
          "[geometry]") {
  Uniform01 rng(5);
  std::vector<Face> faces;
  for (int k = 0; k < 500; ++k)
    faces.push_back(
        {static_cast<int>(rng(0, 60)), static_cast<int>(rng(0, 60)), static_cast<int>(rng(0, 60))});
  faces.push_back({-1, 3, 2});  // not vertex indices: still ordered
  std::vector<Face> expected = faces;
  for (auto& f : expected)
    std::rotate(f.begin(), std::min_element(f.begin(), f.end()), f.end());
  std::sort(expected.begin(), expected.end());
  REQUIRE(canonical_faces(faces) == expected);
  faces.pop_back();
  expected.erase(expected.begin());  // the face starting at -1
  REQUIRE(canonical_faces(faces) == expected);
}

TEST_CASE("count_new_edges: the undirected edges of one face list missing from another",
          "[geometry]") {
  // against a std::set of the edges, on two regular triangulations of the same points and
  // on arbitrary face lists (repeated faces, shared edges, vertices in one list only)
  const auto edges = [](const std::vector<Face>& faces) {
    std::set<std::pair<int, int>> e;
    for (const Face& F : faces)
      for (int i = 0; i < 3; ++i)
        e.emplace(std::min(F[i], F[(i + 1) % 3]), std::max(F[i], F[(i + 1) % 3]));
    return e;
  };
  const auto expected = [&](const std::vector<Face>& before, const std::vector<Face>& after) {
    const auto b = edges(before);
    int n = 0;
    for (const auto& e : edges(after))
      n += !b.count(e);
    return n;
  };
  const PointSet ps = jittered_square(9, 4);
  const Triangulation t0 = regular_triangulation(ps, VertexData<double>(ps.points.size(), 0.0));
  const Triangulation t1 = regular_triangulation(ps, random_scaled_weights(ps, 1.0 / 8, 0.3, 7));
  REQUIRE(expected(t0.faces, t1.faces) > 0);
  CHECK(count_new_edges(t0.faces, t1.faces) == expected(t0.faces, t1.faces));
  CHECK(count_new_edges(t1.faces, t0.faces) == expected(t1.faces, t0.faces));
  CHECK(count_new_edges(t0.faces, t0.faces) == 0);
  Uniform01 rng(9);
  for (int trial = 0; trial < 20; ++trial) {
    std::vector<Face> a, b;
    for (int k = 0; k < 40; ++k) {
      a.push_back({int(rng(0, 25)), int(rng(0, 25)), int(rng(0, 25))});
      b.push_back({int(rng(0, 30)), int(rng(0, 30)), int(rng(0, 30))});
    }
    b.push_back(b.front());
    CHECK(count_new_edges(a, b) == expected(a, b));
  }
  CHECK(count_new_edges({}, {{0, 1, 2}}) == 3);
  CHECK(count_new_edges({{0, 1, 2}}, {}) == 0);
}

TEST_CASE(
    "triangulation: points on the slanted straight edges of a convex domain leave no zero-area "
    "boundary face (PowerDual dualises the result, the boundary is the point set's loop)",
    "[geometry]") {
  // A quadrilateral with no axis-aligned edge: the points a + k/m (b - a) are on the chord
  // only up to round-off, and some land a few ulps outside it.
  const std::vector<Point2> corners = {{0, -3.1}, {5.3, 0.2}, {0.1, 4.7}, {-5.2, 0.3}};
  int slivers_seen = 0;
  for (int m : {4, 7, 12, 25, 40}) {
    std::vector<Point2> pts;
    std::vector<int> loop;
    for (int c = 0; c < 4; ++c)
      for (int k = 0; k < m; ++k) {
        loop.push_back(static_cast<int>(pts.size()));
        pts.push_back(corners[c] + (double(k) / m) * (corners[(c + 1) % 4] - corners[c]));
      }
    // interior points: a lattice strictly inside (barycentric combinations of the corners)
    for (int i = 1; i < m; ++i)
      for (int j = 1; j < m; ++j) {
        const double u = double(i) / m, v = double(j) / m;
        pts.push_back((1 - u) * (1 - v) * corners[0] + u * (1 - v) * corners[1] +
                      u * v * corners[2] + (1 - u) * v * corners[3]);
      }
    const PointSet ps = make_point_set(pts, {loop});
    REQUIRE(ps.convex);
    const VertexData<double> w(ps.size(), 0.0);
    // CGAL's own faces, as the oracle of what round-off does: count its slivers
    for (const Face& f : cgal_regular_faces(ps.points, w).faces) {
      const Point2 &a = ps.points[f[0]], &b = ps.points[f[1]], &c = ps.points[f[2]];
      if ((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() == 0.0) ++slivers_seen;
    }
    const Triangulation t = regular_triangulation(ps, w);
    INFO("m = " << m);
    for (const Face& f : t.faces) {
      const Point2 &a = t.points[f[0]], &b = t.points[f[1]], &c = t.points[f[2]];
      REQUIRE((b - a).x() * (c - a).y() - (b - a).y() * (c - a).x() > 0.0);
    }
    REQUIRE(t.hidden.empty());
    REQUIRE(t.loops.size() == 1);
    // the mesh's boundary is the loop the points were given in (same cyclic sequence)
    std::vector<int> expect = ps.loops[0];
    std::rotate(expect.begin(), std::min_element(expect.begin(), expect.end()), expect.end());
    CHECK(t.loops[0] == expect);
    // Euler: V - E + F = 1 for a disk with every vertex used
    const PowerDiagram d = power_dual(t);
    CHECK(static_cast<int>(t.points.size()) - static_cast<int>(d.topology.edges.size()) +
              static_cast<int>(t.faces.size()) ==
          1);
  }
  CHECK(slivers_seen > 0);  // the set-up does produce CGAL slivers (else the test tests nothing)
}
