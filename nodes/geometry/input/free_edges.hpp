// Free (unsupported) boundary edges that bow inward (paper Sec. 3.4: an unsupported boundary
// vertex must be concave, so a straight free edge cannot stand). A layout puts points along
// the domain's straight edges; where those points are unsupported they are collinear and the
// design fails at some lattice sizes but not at others. bow_unsupported_edges moves them onto
// a circular arc between the edge's corners, bulging into the domain, so that refinement never
// breaks a valid design; check_unsupported_concave names the loop and corner the user wrote
// when an unsupported vertex is still convex.
#pragma once

#include "geometry/input/plan.hpp"

namespace vaultgraph::geometry {

/// The corners of loop `k`: the loop positions whose vertex is not collinear with its two
/// neighbours (the user's polygon corners; points a layout placed along an edge are not).
std::vector<int> loop_corners(const PointSet& ps, int k);

/// For every domain edge (consecutive corners of a loop) whose points in between are all
/// unsupported, moves those points onto the circular arc through the two corners that leaves
/// the chord at half-angle theta into the domain, theta = min(max_half_angle, 0.4 x the turn
/// of each unsupported end corner) and at most a sag (arc height) of a quarter of the points'
/// spacing along the edge (the layout keeps interior points half a spacing away). Sets
/// ps.convex = false when the outer loop changed. Returns the number of points moved. Loops k
/// with keep[k] (a plan's free loops, shaped by their own sag) are left as they are.
int bow_unsupported_edges(PointSet& ps, double max_half_angle = 0.3,
                          const std::vector<bool>& keep = {});

/// Throws GeometryError when an unsupported loop vertex is convex or straight (outside angle
/// >= pi), naming the loop, the corner (index into loop_corners) or the edge between two
/// corners it lies on, and its position. With the placement of make_point_set(Plan): the
/// loop, corner and edge as the plan wrote them (hole 0, corner 3 (x, y)), whatever the arcs'
/// sampling.
void check_unsupported_concave(const PointSet& ps, const PlanPlacement* placement = nullptr);

}  // namespace vaultgraph::geometry
