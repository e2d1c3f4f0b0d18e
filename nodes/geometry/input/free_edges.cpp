// Free boundary edges bowed inward, and the concavity check of unsupported vertices (see
// free_edges.hpp).
#include "geometry/input/free_edges.hpp"

#include <cmath>
#include <cstdio>

#include "geometry/triangulation/predicates.hpp"

namespace vaultgraph::geometry {

namespace {

// angle of the turn at b from the direction a->b to b->c (> 0: left, < 0: right turn)
double turn_angle(const Point2& a, const Point2& b, const Point2& c) {
  const Point2 u = b - a, v = c - b;
  return std::atan2(u.x() * v.y() - u.y() * v.x(), u.dot(v));
}

std::string position(const Point2& p) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "(%.10g, %.10g)", p.x(), p.y());
  return buf;
}

}  // namespace

std::vector<int> loop_corners(const PointSet& ps, int k) {
  const std::vector<int>& L = ps.loops[k];
  const int m = int(L.size());
  std::vector<int> corners;
  for (int j = 0; j < m; ++j) {
    const Point2 &a = ps.points[L[(j + m - 1) % m]], &b = ps.points[L[j]],
                 &c = ps.points[L[(j + 1) % m]];
    const Point2 u = b - a, v = c - b;
    // collinear to round-off of the edge lengths (a layout's points on a straight edge)
    if (std::abs(u.x() * v.y() - u.y() * v.x()) > 1e-12 * u.norm() * v.norm() || u.dot(v) <= 0)
      corners.push_back(j);
  }
  return corners;
}

int bow_unsupported_edges(PointSet& ps, double max_half_angle, const std::vector<bool>& keep) {
  int moved = 0;
  for (int k = 0; k < int(ps.loops.size()); ++k) {
    if (k < int(keep.size()) && keep[k]) continue;
    const std::vector<int>& L = ps.loops[k];
    const int m = int(L.size());
    const std::vector<int> corners = loop_corners(ps, k);
    const int nc = int(corners.size());
    if (nc < 3) continue;  // not a polygon (validate_point_set reports it)
    // the turn at every corner, from the original points (the arcs below change them)
    std::vector<double> turn(nc);
    for (int c = 0; c < nc; ++c) {
      const int j = corners[c];
      turn[c] =
          turn_angle(ps.points[L[(j + m - 1) % m]], ps.points[L[j]], ps.points[L[(j + 1) % m]]);
    }
    // the half-angle an unsupported corner leaves to each adjacent arc: 0.4 of its right
    // turn (two arcs take 0.8 of it: the corner stays a right turn, i.e. concave); a convex
    // corner gets none (check_unsupported_concave reports it)
    auto room = [&](int c) {
      if (ps.supported[L[corners[c]]]) return max_half_angle;
      return turn[c] < 0 ? 0.4 * -turn[c] : 0.0;
    };
    std::vector<std::pair<int, Point2>> moves;
    for (int c = 0; c < nc; ++c) {
      const int j0 = corners[c], j1 = corners[(c + 1) % nc];
      const int inner = (j1 - j0 + m) % m - 1;  // points strictly between the corners
      if (inner <= 0) continue;
      bool free_edge = true;
      for (int s = 1; s <= inner && free_edge; ++s)
        free_edge = !ps.supported[L[(j0 + s) % m]];
      if (!free_edge) continue;
      const Point2 P0 = ps.points[L[j0]], P1 = ps.points[L[j1]];
      const double chord = (P1 - P0).norm();
      const Point2 u = (P1 - P0) / chord, n(-u.y(), u.x());  // n: into the domain (left)
      // sag of the arc with half-angle theta: chord tan(theta / 2) / 2 (<= a quarter of the
      // spacing of the points along the edge)
      const double spacing = chord / (inner + 1);
      const double theta_sag = 2 * std::atan(0.5 * spacing / chord);
      const double theta = std::min({max_half_angle, room(c), room((c + 1) % nc), theta_sag});
      if (!(theta > 0)) continue;
      // circle through P0, P1: radius R = chord / (2 sin theta), centre mid - n R cos theta;
      // the point at chord coordinate x (from the middle) rises to sqrt(R^2 - x^2) - R cos
      // theta
      const double R = chord / (2 * std::sin(theta)), below = R * std::cos(theta);
      const Point2 mid = 0.5 * (P0 + P1);
      for (int s = 1; s <= inner; ++s) {
        const int v = L[(j0 + s) % m];
        const double x = (ps.points[v] - mid).dot(u);
        moves.push_back({v, mid + x * u + (std::sqrt(R * R - x * x) - below) * n});
      }
    }
    for (const auto& [v, p] : moves)
      ps.points[v] = p;
    moved += int(moves.size());
    if (k == 0 && !moves.empty()) ps.convex = false;
  }
  return moved;
}

namespace {

// Where loop position j of loop k is in the plan as written: "corner i (x, y)" or "on the
// edge from corner i (x, y) to corner i' (x, y)" (the last corner at or before j in loop
// order, and the next one), at the vertex's position.
std::string written_place(const PlanPlacement& plan, int k, int j, const Point2& at) {
  const std::vector<int>& pos = plan.corner_position[k];
  const std::vector<Point2>& corners = plan.corners[k];
  const int n = int(pos.size());
  int before = -1, after = -1;
  for (int i = 0; i < n; ++i) {
    if (pos[i] == j) return "corner " + std::to_string(i) + " " + position(corners[i]);
    if (pos[i] < j && (before < 0 || pos[i] > pos[before])) before = i;
  }
  if (before < 0)  // j before every corner: after the last one, cyclically
    for (int i = 0; i < n; ++i)
      if (before < 0 || pos[i] > pos[before]) before = i;
  for (int i = 0; i < n; ++i)  // the next corner in loop order
    if (pos[i] > pos[before] && (after < 0 || pos[i] < pos[after])) after = i;
  if (after < 0)
    for (int i = 0; i < n; ++i)
      if (after < 0 || pos[i] < pos[after]) after = i;
  return "on the edge from corner " + std::to_string(before) + " " + position(corners[before]) +
         " to corner " + std::to_string(after) + " " + position(corners[after]) + ", at " +
         position(at);
}

}  // namespace

void check_unsupported_concave(const PointSet& ps, const PlanPlacement* placement) {
  for (int k = 0; k < int(ps.loops.size()); ++k) {
    const std::vector<int>& L = ps.loops[k];
    const int m = int(L.size());
    const std::vector<int> corners = loop_corners(ps, k);
    for (int j = 0; j < m; ++j) {
      const int v = L[j];
      if (ps.supported[v] ||
          orientation(ps.points[L[(j + m - 1) % m]], ps.points[v], ps.points[L[(j + 1) % m]]) < 0)
        continue;
      if (placement)
        throw GeometryError("loop " + std::to_string(k) + " (" +
                            (k == 0 ? "outer" : "hole " + std::to_string(k - 1)) + "), " +
                            written_place(*placement, k, j, ps.points[v]) +
                            ": unsupported but convex (outside angle >= pi); a free boundary "
                            "must bow into the domain (paper Sec. 3.4): give its edges a sag > 0, "
                            "support that corner, or give the loop a concave shape there");
      // where the user wrote it: a corner, or the edge after the last corner before j
      std::string where;
      int before = -1;
      for (int c = 0; c < int(corners.size()); ++c) {
        if (corners[c] == j) where = "corner " + std::to_string(c);
        if (corners[c] < j) before = c;
      }
      if (where.empty() && !corners.empty()) {
        const int c0 = before < 0 ? int(corners.size()) - 1 : before;
        where = "a point on the edge from corner " + std::to_string(c0) + " to corner " +
                std::to_string((c0 + 1) % int(corners.size()));
      }
      throw GeometryError("loop " + std::to_string(k) + (k == 0 ? " (outer)" : " (hole)") + ", " +
                          where + " " + position(ps.points[v]) +
                          ": unsupported but convex (outside angle >= pi); a free boundary "
                          "must bow into the domain (paper Sec. 3.4): support that corner, or "
                          "give the loop a concave shape there");
    }
  }
}

}  // namespace vaultgraph::geometry
