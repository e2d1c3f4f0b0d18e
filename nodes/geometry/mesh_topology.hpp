// Connectivity of a planar triangle mesh on indexed vertices: undirected edges with their two
// faces and the CCW ring of faces around each vertex. Connectivity only; positions, weights
// and force densities are VertexData / EdgeData attached by index (STYLE.md habit 3).
#pragma once

#include "geometry/types.hpp"

namespace vaultgraph::geometry {

struct MeshTopology {
  int num_vertices = 0;
  std::vector<Face> faces;  ///< CCW in xy
  /// Undirected edges (i < j), sorted lexicographically: edge order is deterministic.
  EdgeData<Edge> edges;
  /// edge_faces[e] = {face left of i->j, face right of i->j}; -1 where there is none.
  /// An interior edge has both, a boundary edge exactly one.
  EdgeData<std::array<int, 2>> edge_faces;
  /// Faces around vertex i in CCW order. For a boundary vertex the ring starts at the face
  /// left of its outgoing boundary edge and ends at the face right of its incoming one.
  VertexData<std::vector<int>> vertex_faces;
  /// Neighbours of vertex i in CCW order (for a boundary vertex: #faces + 1 of them).
  VertexData<std::vector<int>> vertex_neighbors;
  /// Edges around vertex i, in the order of vertex_neighbors.
  VertexData<std::vector<int>> vertex_edges;
  VertexData<bool> on_boundary;  ///< incident to a boundary edge
  VertexData<bool> isolated;     ///< in no face (e.g. hidden)

  int num_edges() const { return static_cast<int>(edges.size()); }
  bool is_boundary_edge(int e) const { return edge_faces[e][0] < 0 || edge_faces[e][1] < 0; }
  /// Index of edge {i, j} or -1. Cost O(degree).
  int find_edge(int i, int j) const;
};

/// Builds the connectivity. Throws GeometryError naming the edge (i, j) when an edge has
/// more than two faces or two faces with the same orientation, and naming the vertex when
/// its faces do not form a single fan (non-manifold vertex). Cost O(#F log #F).
MeshTopology build_topology(int num_vertices, const std::vector<Face>& faces);

/// Boundary loops of a mesh as vertex index cycles, each with the mesh on its left.
std::vector<std::vector<int>> boundary_loops(const MeshTopology& topo);
/// Same from faces alone, without building the full topology (one sort of 3 #F keys).
std::vector<std::vector<int>> boundary_loops(int num_vertices, const std::vector<Face>& faces);

}  // namespace vaultgraph::geometry
