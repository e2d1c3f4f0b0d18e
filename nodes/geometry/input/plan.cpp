// Plans with circular-arc edges, per-loop spacing and support, and columns; their point sets
// (see plan.hpp).
#include "geometry/input/plan.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>
#include <unordered_map>

#include "geometry/core/number_text.hpp"
#include "geometry/input/polygon.hpp"

namespace vaultgraph::geometry {

namespace {

// ArcEdge a -> b as a circular arc of sag s x chord to its left (s < 0: right). Half-angle
// theta = 2 atan(2 s) (sag = c tan(theta / 2) / 2), signed radius R = c / (2 sin theta),
// centre = mid - n R cos theta; the point at t in [0, 1] is centre + R (sin phi u + cos phi n),
// phi = theta (2 t - 1): a at t = 0, b at t = 1, mid + s c n at t = 1/2.
struct ArcEdge {
  Point2 a, b, u, n, mid, centre;
  double chord = 0, theta = 0, R = 0;

  ArcEdge(const Point2& a_, const Point2& b_, double sag) : a(a_), b(b_) {
    chord = (b - a).norm();
    u = (b - a) / chord;
    n = Point2(-u.y(), u.x());
    mid = 0.5 * (a + b);
    theta = 2 * std::atan(2 * sag);
    if (curved()) {
      R = chord / (2 * std::sin(theta));
      centre = mid - n * (R * std::cos(theta));
    }
  }
  bool curved() const { return theta != 0; }
  double length() const { return curved() ? chord * theta / std::sin(theta) : chord; }
  Point2 at(double t) const {
    if (!curved()) return a + (b - a) * t;
    const double phi = theta * (2 * t - 1);
    return centre + R * (std::sin(phi) * u + std::cos(phi) * n);
  }
  // strictly on the side of the chord line the arc bulges to
  bool bulge_side(const Point2& q) const { return (q - mid).dot(n) * theta > 0; }
  double distance(const Point2& q) const {
    if (!curved()) return distance_to_segment(q, a, b);
    const Point2 d = q - centre;
    const double r = d.norm();
    // the circle point in q's direction lies on the arc iff it is on the bulge side
    if (r > 0 && bulge_side(centre + d * (std::abs(R) / r))) return std::abs(r - std::abs(R));
    return std::min((q - a).norm(), (q - b).norm());
  }
  // the arc's extreme points in +-x, +-y (for the bounding box)
  std::vector<Point2> extremes() const {
    std::vector<Point2> e{a, b};
    if (curved())
      for (const Point2& dir : {Point2(1, 0), Point2(-1, 0), Point2(0, 1), Point2(0, -1)})
        if (bulge_side(centre + std::abs(R) * dir)) e.push_back(centre + std::abs(R) * dir);
    return e;
  }
};

std::vector<ArcEdge> edges_of(const PlanLoop& L) {
  std::vector<ArcEdge> e;
  const std::size_t m = L.corners.size();
  for (std::size_t i = 0; i < m; ++i)
    e.emplace_back(L.corners[i], L.corners[(i + 1) % m], L.bulge.empty() ? 0.0 : L.bulge[i]);
  return e;
}

// A polyline close to the loop (16 parts per arc): orientation, area and crossing checks.
// part_edge[k]: the edge that part k belongs to.
std::vector<Point2> coarse_polyline(const std::vector<ArcEdge>& edges,
                                    std::vector<int>* part_edge) {
  std::vector<Point2> q;
  for (std::size_t i = 0; i < edges.size(); ++i) {
    const int parts = edges[i].curved() ? 16 : 1;
    for (int k = 0; k < parts; ++k) {
      q.push_back(edges[i].at(double(k) / parts));
      if (part_edge) part_edge->push_back(int(i));
    }
  }
  return q;
}

// angle of the turn at b from a->b to b->c (> 0 left)
double turn_angle(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 u = b - a, v = c - b;
  return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
}

// A loop after normalisation: oriented (outer CCW, holes CW), its free sag applied, with the
// index as written of each corner.
struct Loop {
  PlanLoop plan;
  std::vector<int> written;  // written[j]: the index as written of corner j
  std::vector<ArcEdge> edges;
  std::vector<bool> wall;  // edge j lies on a wall: straight and supported
};

// Whether the straight edge a-b lies on wall segment w (both ends within 1e-9 of it, scaled).
bool on_wall(const Point2& a, const Point2& b, const std::pair<Point2, Point2>& w) {
  const double tol =
      1e-9 * (1 + std::max({std::abs(a.x()), std::abs(a.y()), std::abs(b.x()), std::abs(b.y())}));
  return distance_to_segment(a, w.first, w.second) <= tol &&
         distance_to_segment(b, w.first, w.second) <= tol;
}

// The user's edge index of normalised edge j (from written corner written[j] to written[j+1],
// which is written edge written[j] as given, or written[j + 1] when the loop was reversed).
int written_edge(const Loop& L, int j, bool reversed) {
  const int m = int(L.written.size());
  return reversed ? L.written[(j + 1) % m] : L.written[j];
}

void check_loop(const PlanLoop& L, int k) {
  const std::string name = plan_loop_name(k);
  const std::size_t m = L.corners.size();
  if (!L.bulge.empty() && L.bulge.size() != m)
    throw GeometryError(name + ": " + std::to_string(L.bulge.size()) + " edge sags for " +
                        std::to_string(m) + " edges");
  bool curved = false;
  for (double s : L.bulge) {
    if (!std::isfinite(s)) throw GeometryError(name + ": an edge sag is not finite");
    curved = curved || s != 0;
  }
  if (m < (curved ? 2u : 3u)) throw GeometryError(name + " has fewer than 3 corners");
  for (std::size_t i = 0; i < m; ++i) {
    if (!std::isfinite(L.corners[i].x()) || !std::isfinite(L.corners[i].y()))
      throw GeometryError(name + " corner " + std::to_string(i) + " has a non-finite coordinate");
    if (L.corners[i] == L.corners[(i + 1) % m])
      throw GeometryError(name + " corners " + std::to_string(i) + " and " +
                          std::to_string((i + 1) % m) + " coincide at " +
                          format_point(L.corners[i]));
  }
  if (!L.supported && !std::isnan(L.sag) && !(L.sag >= 0 && std::isfinite(L.sag)))
    throw GeometryError(name + ": the sag of a free edge must be a finite number >= 0");
  if (std::abs(signed_area(coarse_polyline(edges_of(L), nullptr))) <= 0)
    throw GeometryError(name + " has zero area");
}

// Orient (outer CCW, holes CW: the domain to the left of every edge) and bow an unsupported
// loop's straight edges into the domain (to the left) by its sag.
Loop normalise(const PlanLoop& in, int k, bool* reversed,
               const std::vector<std::pair<Point2, Point2>>& walls, std::vector<bool>* wall_used) {
  Loop L{in, {}, {}, {}};
  const int m = int(in.corners.size());
  if (L.plan.bulge.empty()) L.plan.bulge.assign(m, 0.0);
  for (int j = 0; j < m; ++j)
    L.written.push_back(j);
  const double area = signed_area(coarse_polyline(edges_of(L.plan), nullptr));
  *reversed = (k == 0) != (area > 0);
  if (*reversed) {
    // reversed corner j is corner m-1-j as written, reversed edge j the written edge m-2-j
    // run backwards: its left is the written edge's right
    std::vector<double> bulge(m);
    for (int j = 0; j < m; ++j)
      bulge[j] = -L.plan.bulge[(2 * m - 2 - j) % m];
    std::reverse(L.plan.corners.begin(), L.plan.corners.end());
    std::reverse(L.written.begin(), L.written.end());
    L.plan.bulge = bulge;
  }
  L.wall.assign(m, false);
  for (int j = 0; j < m; ++j)
    for (std::size_t w = 0; w < walls.size(); ++w)
      if (L.plan.bulge[j] == 0 &&
          on_wall(L.plan.corners[j], L.plan.corners[(j + 1) % m], walls[w])) {
        L.wall[j] = true;
        (*wall_used)[w] = true;
      }
  if (!in.supported) {
    // turns at the corners, with the half-angles of the arcs already there (an arc bulging
    // left turns the tangent left by theta at its start and right by theta at its end)
    std::vector<double> theta(m);
    for (int j = 0; j < m; ++j)
      theta[j] = 2 * std::atan(2 * L.plan.bulge[j]);
    std::vector<bool> was_straight(m);
    for (int j = 0; j < m; ++j)
      was_straight[j] = L.plan.bulge[j] == 0;
    auto straight = [&](int j) { return bool(was_straight[j]); };
    // room at corner j for the straight edges next to it: 0.8 of what keeps it a right turn
    auto room = [&](int j) {
      const int before = (j + m - 1) % m;
      if (L.wall[before] || L.wall[j]) return M_PI;  // a wall's corner is supported
      const Point2 &a = L.plan.corners[before], &b = L.plan.corners[j],
                   &c = L.plan.corners[(j + 1) % m];
      double turn = turn_angle(a, b, c) + theta[before] + theta[j];
      const int free = int(straight(before)) + int(straight(j));
      return turn < 0 && free > 0 ? 0.8 * -turn / free : 0.0;
    };
    for (int j = 0; j < m; ++j) {
      if (!straight(j) || L.wall[j]) continue;
      double th;
      if (std::isnan(in.sag))
        th = std::min({2 * std::atan(2 * kDefaultFreeSag), room(j), room((j + 1) % m)});
      else
        th = 2 * std::atan(2 * in.sag);
      L.plan.bulge[j] = std::tan(th / 2) / 2;
    }
  }
  L.edges = edges_of(L.plan);
  return L;
}

// Inside the region loop k encloses (the outer loop's domain, or the opening of a hole). In
// the circular segment between an arc and its chord (the chord included) the arc decides:
// the region has the segment when the arc bulges out of it (a hole's domain is to the left
// of its edges, the opening to the right); elsewhere the polygon of the corners decides. The
// chord is widened by 1e-9 of its length: the polygon test is ambiguous on it, and a point
// that close to a chord is far from the arc, so taking it for the segment's only ever leaves
// out a lattice point deep in an opening or next to a bulging free edge.
bool inside_loop(const Loop& L, int k, const Point2& q) {
  for (const ArcEdge& e : L.edges)
    if (e.curved() && (q - e.mid).dot(e.n) * (e.theta > 0 ? 1 : -1) >= -1e-9 * e.chord &&
        (q - e.centre).norm() < std::abs(e.R))
      return (k == 0) == (e.theta < 0);
  return point_in_polygon(q, L.plan.corners);
}

double distance_to_loop(const Loop& L, const Point2& q) {
  double d = std::numeric_limits<double>::infinity();
  for (const ArcEdge& e : L.edges)
    d = std::min(d, e.distance(q));
  return d;
}

// Crossings between any two loops and within a loop (on the coarse polylines), holes inside
// the outer loop and not inside one another; edges and corners named as written.
void check_crossings(const std::vector<Loop>& loops, const std::vector<bool>& reversed) {
  std::vector<std::vector<Point2>> poly(loops.size());
  std::vector<std::vector<int>> part_edge(loops.size());
  for (std::size_t l = 0; l < loops.size(); ++l)
    poly[l] = coarse_polyline(loops[l].edges, &part_edge[l]);
  auto edge_name = [&](std::size_t l, int part) {
    const int e = written_edge(loops[l], part_edge[l][part], reversed[l]);
    const int m = int(loops[l].written.size());
    return " edge " + std::to_string(e) + " (corners " + std::to_string(e) + "-" +
           std::to_string((e + 1) % m) + ")";
  };
  for (std::size_t l = 0; l < loops.size(); ++l)
    for (std::size_t m = l; m < loops.size(); ++m) {
      const auto &A = poly[l], &B = poly[m];
      for (std::size_t i = 0; i < A.size(); ++i)
        for (std::size_t j = (l == m ? i + 1 : 0); j < B.size(); ++j) {
          if (l == m && (j == i + 1 || (i == 0 && j == A.size() - 1))) continue;
          if (segments_intersect(A[i], A[(i + 1) % A.size()], B[j], B[(j + 1) % B.size()]))
            throw GeometryError(plan_loop_name(int(m)) + edge_name(m, int(j)) + " crosses " +
                                plan_loop_name(int(l)) + edge_name(l, int(i)));
        }
    }
  for (std::size_t l = 1; l < loops.size(); ++l) {
    const Point2 c0 = loops[l].plan.corners[reversed[l] ? loops[l].written.size() - 1 : 0];
    if (!inside_loop(loops[0], 0, c0))
      throw GeometryError(plan_loop_name(int(l)) + " corner 0 " + format_point(c0) +
                          " lies outside the outer loop");
    for (std::size_t m = 1; m < loops.size(); ++m)
      if (m != l && inside_loop(loops[m], int(m), c0))
        throw GeometryError(plan_loop_name(int(l)) + " lies inside " + plan_loop_name(int(m)));
  }
}

// Points closer than `radius` to a given point: a hash grid of cell size `radius`.
class NearGrid {
 public:
  explicit NearGrid(double radius) : r_(radius) {}
  void add(const Point2& p) {
    cells_[key(cell(p.x()), cell(p.y()))].push_back(int(pts_.size()));
    pts_.push_back(p);
  }
  // the first added point closer than radius to q, or -1
  int near(const Point2& q) const {
    const long long cx = cell(q.x()), cy = cell(q.y());
    int found = -1;
    for (long long dx = -1; dx <= 1; ++dx)
      for (long long dy = -1; dy <= 1; ++dy) {
        auto it = cells_.find(key(cx + dx, cy + dy));
        if (it == cells_.end()) continue;
        for (int i : it->second)
          if ((pts_[i] - q).norm() < r_ && (found < 0 || i < found)) found = i;
      }
    return found;
  }

 private:
  long long cell(double v) const { return (long long)std::floor(v / r_); }
  static long long key(long long x, long long y) { return x * 2654435761LL ^ y; }
  double r_;
  std::vector<Point2> pts_;
  std::unordered_map<long long, std::vector<int>> cells_;
};

}  // namespace

std::string plan_loop_name(int k) {
  return k == 0 ? std::string("outer loop") : "hole " + std::to_string(k - 1);
}

PlanLoop polygon_loop(std::vector<Point2> corners) {
  PlanLoop L;
  L.corners = std::move(corners);
  return L;
}

PlanLoop circle_loop(const Point2& centre, double radius) {
  PlanLoop L;
  L.corners = {centre + Point2(radius, 0), centre + Point2(0, radius), centre - Point2(radius, 0),
               centre - Point2(0, radius)};
  // a quarter arc (90 degrees) bulges to the right of its CCW chord by tan(pi / 8) / 2
  L.bulge.assign(4, -std::tan(M_PI / 8) / 2);
  return L;
}

PlanLoop arc_loop(const Point2& centre, double radius, double from_deg, double to_deg) {
  const double span = (to_deg - from_deg) * M_PI / 180;
  if (!(span > 0 && span < 2 * M_PI) || !(radius > 0))
    throw GeometryError("an arc needs radius > 0 and 0 < to - from < 360 degrees");
  PlanLoop L;
  const double a0 = from_deg * M_PI / 180, a1 = to_deg * M_PI / 180;
  L.corners = {centre + radius * Point2(std::cos(a0), std::sin(a0)),
               centre + radius * Point2(std::cos(a1), std::sin(a1))};
  // a CCW arc of central angle span bulges right of its chord by tan(span / 4) / 2
  L.bulge = {-std::tan(span / 4) / 2, 0.0};
  return L;
}

PlanLoop arc_loop(const Point2& a, const Point2& b, const Point2& c) {
  const double d = 2 * cross(a, b, c);
  const double chord = (c - a).norm();
  if (!(std::abs(d) > 1e-12 * chord * chord) || a == c)
    throw GeometryError("an arc's three points " + format_point(a) + ", " + format_point(b) + ", " +
                        format_point(c) + " are collinear");
  // circumcentre (translated to a)
  const Point2 B = b - a, C = c - a;
  const Point2 o = a + Point2(C.y() * B.squaredNorm() - B.y() * C.squaredNorm(),
                              B.x() * C.squaredNorm() - C.x() * B.squaredNorm()) /
                           d;
  const double R = (a - o).norm();
  // the arc through b: its apex is R beyond the centre's signed distance from the chord, on
  // b's side; b left of a->c bulges left
  const Point2 u = (c - a) / chord, n(-u.y(), u.x());
  const double side = (b - a).dot(n) > 0 ? 1.0 : -1.0;
  const double height = R + side * (o - a).dot(n);
  PlanLoop L;
  L.corners = {a, c};
  L.bulge = {side * height / chord, 0.0};
  return L;
}

std::vector<Point2> sample_edge(const Point2& a, const Point2& b, double bulge, double spacing) {
  const ArcEdge e(a, b, bulge);
  const int parts = int(std::max(1.0, std::ceil(e.length() / spacing - 1e-9)));
  std::vector<Point2> q;
  q.reserve(parts);
  q.push_back(a);
  for (int k = 1; k < parts; ++k)
    q.push_back(e.at(double(k) / parts));
  return q;
}

Plan plan_from_domain(const Domain& domain) {
  Plan p;
  p.loops.push_back(polygon_loop(domain.outer));
  for (const auto& h : domain.holes)
    p.loops.push_back(polygon_loop(h));
  return p;
}

PointSet make_point_set(const Plan& plan, const LayoutParams& prm, PlanPlacement* placement) {
  if (plan.loops.empty()) throw GeometryError("the plan has no outer loop");
  std::vector<Loop> loops;
  std::vector<bool> reversed, wall_used(plan.walls.size(), false);
  for (std::size_t k = 0; k < plan.loops.size(); ++k) {
    check_loop(plan.loops[k], int(k));
    bool rev = false;
    loops.push_back(normalise(plan.loops[k], int(k), &rev, plan.walls, &wall_used));
    reversed.push_back(rev);
  }
  for (std::size_t w = 0; w < plan.walls.size(); ++w)
    if (!wall_used[w])
      throw GeometryError("wall " + std::to_string(w) + " " + format_point(plan.walls[w].first) +
                          " - " + format_point(plan.walls[w].second) +
                          " lies along no straight edge of a loop (a wall is a boundary edge, "
                          "its ends at corners)");
  check_crossings(loops, reversed);

  double xmin = loops[0].plan.corners[0].x(), xmax = xmin;
  double ymin = loops[0].plan.corners[0].y(), ymax = ymin;
  for (const ArcEdge& e : loops[0].edges)
    for (const Point2& q : e.extremes()) {
      xmin = std::min(xmin, q.x()), xmax = std::max(xmax, q.x());
      ymin = std::min(ymin, q.y()), ymax = std::max(ymax, q.y());
    }
  double area = 0;
  for (const Loop& L : loops)
    area += signed_area(coarse_polyline(L.edges, nullptr));  // holes are CW: negative

  const bool grid = prm.layout != Layout::random;
  if (grid && (prm.nx < 2 || prm.ny < 2))
    throw GeometryError("grid layout needs nx >= 2 and ny >= 2 (got " + std::to_string(prm.nx) +
                        " x " + std::to_string(prm.ny) + ")");
  if (!grid && prm.n < 0) throw GeometryError("random layout needs n >= 0");
  const double hx = grid ? (xmax - xmin) / (prm.nx - 1) : 0.0;
  const double hy = grid ? (ymax - ymin) / (prm.ny - 1) : 0.0;
  double spacing = prm.boundary_spacing;
  if (spacing <= 0) spacing = grid ? std::min(hx, hy) : std::sqrt(area / std::max(prm.n, 1));
  if (!(spacing > 0) || !std::isfinite(spacing))
    throw GeometryError("boundary spacing must be positive and finite");
  std::vector<double> loop_spacing;
  for (const Loop& L : loops)
    loop_spacing.push_back(L.plan.spacing > 0 ? L.plan.spacing : spacing);

  // counts in double first: a tiny spacing must not overflow the int counts below
  double boundaryPoints = 0;
  for (std::size_t k = 0; k < loops.size(); ++k)
    for (const ArcEdge& e : loops[k].edges)
      boundaryPoints += std::max(1.0, std::ceil(e.length() / loop_spacing[k] - 1e-9));
  const double layoutPoints = grid ? double(prm.nx) * double(prm.ny) : double(prm.n);
  double linePoints = 0;
  for (const auto& [a, b] : plan.support_lines)
    linePoints += std::ceil((b - a).norm() / spacing) + 1;
  if (!(boundaryPoints + layoutPoints + double(plan.columns.size()) + linePoints <= kMaxPoints)) {
    std::ostringstream why;
    why << "boundary_spacing " << Shortest{spacing} << " and "
        << (grid ? "nx x ny = " + std::to_string(prm.nx) + " x " + std::to_string(prm.ny)
                 : "n = " + std::to_string(prm.n))
        << " would make " << G6{boundaryPoints + layoutPoints} << " points (" << G6{boundaryPoints}
        << " on the boundary); the limit is " << kMaxPoints;
    throw GeometryError(why.str());
  }

  PlanPlacement where;
  std::vector<Point2> points;
  std::vector<std::vector<int>> loopIndex;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const Loop& L = loops[k];
    std::vector<int> loop;
    where.corner_position.emplace_back(L.written.size());
    where.corners.push_back(plan.loops[k].corners);
    for (std::size_t j = 0; j < L.edges.size(); ++j) {
      where.corner_position[k][L.written[j]] = int(loop.size());
      for (const Point2& q :
           sample_edge(L.edges[j].a, L.edges[j].b, L.plan.bulge[j], loop_spacing[k])) {
        if (L.wall[j]) where.wall_vertices.push_back(int(points.size()));
        loop.push_back(int(points.size()));
        points.push_back(q);
      }
      if (L.wall[j])  // the wall's far corner: the first point of the next edge
        where.wall_vertices.push_back(j + 1 < L.edges.size() ? int(points.size()) : loop[0]);
    }
    loopIndex.push_back(std::move(loop));
  }

  // each loop's bounding box grown by half its spacing: a point outside it is neither in the
  // loop nor near it (most lattice points, for an opening)
  std::vector<std::array<double, 4>> box;
  for (std::size_t k = 0; k < loops.size(); ++k) {
    const double h = 0.5 * loop_spacing[k];
    std::array<double, 4> b{loops[k].edges[0].a.x(), loops[k].edges[0].a.y(),
                            loops[k].edges[0].a.x(), loops[k].edges[0].a.y()};
    for (const ArcEdge& e : loops[k].edges)
      for (const Point2& q : e.extremes())
        b = {std::min(b[0], q.x()), std::min(b[1], q.y()), std::max(b[2], q.x()),
             std::max(b[3], q.y())};
    box.push_back({b[0] - h, b[1] - h, b[2] + h, b[3] + h});
  }
  auto in_box = [&](std::size_t k, const Point2& q) {
    return q.x() >= box[k][0] && q.y() >= box[k][1] && q.x() <= box[k][2] && q.y() <= box[k][3];
  };
  auto inside = [&](const Point2& q) {
    if (!inside_loop(loops[0], 0, q)) return false;
    for (std::size_t k = 1; k < loops.size(); ++k)
      if (in_box(k, q) && inside_loop(loops[k], int(k), q)) return false;
    return true;
  };
  // the loop closer to q than half its spacing, or -1
  auto near_loop = [&](const Point2& q) {
    for (std::size_t k = 0; k < loops.size(); ++k)
      if (in_box(k, q) && distance_to_loop(loops[k], q) < 0.5 * loop_spacing[k]) return int(k);
    return -1;
  };

  // columns and support line sites: inside, half a spacing from the loops and one another
  struct Site {
    std::string name;
    Point2 p;
    int line;  // -1: a column
  };
  std::vector<Site> sites;
  for (std::size_t i = 0; i < plan.columns.size(); ++i)
    sites.push_back({"column " + std::to_string(i), plan.columns[i], -1});
  for (std::size_t i = 0; i < plan.support_lines.size(); ++i) {
    const auto& [a, b] = plan.support_lines[i];
    if (!(a != b)) throw GeometryError("support line " + std::to_string(i) + " has equal ends");
    const int parts = int(std::max(1.0, std::ceil((b - a).norm() / spacing - 1e-9)));
    for (int k = 0; k <= parts; ++k)
      sites.push_back({"support line " + std::to_string(i) + " site " + std::to_string(k),
                       k == parts ? b : a + (b - a) * (double(k) / parts), int(i)});
  }
  where.support_line_vertices.resize(plan.support_lines.size());
  const double margin = 0.5 * spacing;
  NearGrid columns(margin);
  std::vector<int> added;  // added[k]: the site of the k-th point in `columns`
  for (std::size_t i = 0; i < sites.size(); ++i) {
    const Point2& c = sites[i].p;
    const std::string name = sites[i].name + " " + format_point(c);
    if (!std::isfinite(c.x()) || !std::isfinite(c.y()))
      throw GeometryError(name + " has a non-finite coordinate");
    // a support line may run up to a loop: its sites there are the loop's
    if (sites[i].line >= 0 && near_loop(c) >= 0) continue;
    if (!inside_loop(loops[0], 0, c)) throw GeometryError(name + " lies outside the outer loop");
    for (std::size_t k = 1; k < loops.size(); ++k)
      if (inside_loop(loops[k], int(k), c))
        throw GeometryError(name + " lies in " + plan_loop_name(int(k)) + " (an opening)");
    if (const int k = near_loop(c); k >= 0) {
      std::ostringstream why;
      why << name << " is " << G6{distance_to_loop(loops[k], c)} << " from the "
          << plan_loop_name(k) << ", closer than half its boundary spacing " << G6{loop_spacing[k]}
          << " (on top of a boundary site)";
      throw GeometryError(why.str());
    }
    if (const int near = columns.near(c); near >= 0) {
      const int j = added[near];
      std::ostringstream why;
      why << name << " is " << G6{(c - sites[j].p).norm()} << " from " << sites[j].name << " "
          << format_point(sites[j].p) << ", closer than half the boundary spacing " << G6{spacing}
          << " (on top of another site)";
      throw GeometryError(why.str());
    }
    columns.add(c);
    added.push_back(int(i));
    (sites[i].line < 0 ? where.column_vertex : where.support_line_vertices[sites[i].line])
        .push_back(int(points.size()));
    points.push_back(c);
  }

  auto accept = [&](const Point2& q) {
    return inside(q) && near_loop(q) < 0 && columns.near(q) < 0;
  };
  Uniform01 rng(prm.seed);
  if (grid) {
    for (int j = 0; j < prm.ny; ++j) {
      for (int i = 0; i < prm.nx; ++i) {
        Point2 q(xmin + i * hx, ymin + j * hy);
        if (prm.layout == Layout::jittered_grid) {
          // two draws per lattice node, always, so the jitter of a node does not depend on
          // which other nodes were accepted
          const double dx = rng(-1.0, 1.0), dy = rng(-1.0, 1.0);
          q += Point2(dx * prm.jitter * hx, dy * prm.jitter * hy);
        }
        if (accept(q)) points.push_back(q);
      }
    }
  } else {
    const long max_tries = 1000L * std::max(prm.n, 1) + 1000;
    long tries = 0;
    int got = 0;
    while (got < prm.n) {
      if (++tries > max_tries)
        throw GeometryError("random layout: could only place " + std::to_string(got) + " of " +
                            std::to_string(prm.n) + " points inside the domain");
      const double x = rng(xmin, xmax), y = rng(ymin, ymax);
      const Point2 q(x, y);
      if (accept(q)) points.push_back(q), ++got;
    }
  }
  PointSet ps = make_point_set(points, loopIndex);
  for (std::size_t k = 0; k < loops.size(); ++k)
    if (!plan.loops[k].supported)
      for (int v : ps.loops[k])
        ps.supported[v] = false;
  for (int v : where.column_vertex)
    ps.supported[v] = true;
  for (int v : where.wall_vertices)
    ps.supported[v] = true;
  for (const auto& line : where.support_line_vertices)
    for (int v : line)
      ps.supported[v] = true;
  if (placement) *placement = std::move(where);
  return ps;
}

}  // namespace vaultgraph::geometry
