// Connectivity of a planar triangle mesh on indexed vertices: undirected edges with their two
// faces and the CCW ring of faces around each vertex. Connectivity only; positions, weights
// and force densities are VertexData / EdgeData attached by index (STYLE.md habit 3).
#pragma once

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// Variable-length lists stored in one array (CSR): lists[i] is a read-only view with
/// size(), operator[], begin()/end(), front()/back(). One allocation for all elements instead
/// of one per element (at 1e6 vertices the per-vertex vectors cost more than the geometry).
template <class T>
class PackedLists {
 public:
  struct View {
    const T* b;
    const T* e;
    const T* begin() const { return b; }
    const T* end() const { return e; }
    std::size_t size() const { return static_cast<std::size_t>(e - b); }
    bool empty() const { return b == e; }
    const T& operator[](std::size_t k) const { return b[k]; }
    const T& front() const { return *b; }
    const T& back() const { return *(e - 1); }
  };
  View operator[](int i) const { return {data_.data() + start_[i], data_.data() + start_[i + 1]}; }
  int size() const { return static_cast<int>(start_.size()) - 1; }
  /// Building, list by list in index order: start_list() opens list size(), push appends.
  void reserve(std::size_t lists, std::size_t entries) {
    start_.reserve(lists + 1);
    data_.reserve(entries);
  }
  void start_list() { start_.push_back(static_cast<int>(data_.size())); }
  void push(const T& v) {
    data_.push_back(v);
    start_.back() = static_cast<int>(data_.size());
  }

 private:
  // list i is data_[start_[i] .. start_[i+1]); invariant: start_.back() == data_.size()
  std::vector<int> start_{0};
  std::vector<T> data_;
};
using IndexLists = PackedLists<int>;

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
  IndexLists vertex_faces;
  /// Neighbours of vertex i in CCW order (for a boundary vertex: #faces + 1 of them).
  IndexLists vertex_neighbors;
  /// Edges around vertex i, in the order of vertex_neighbors.
  IndexLists vertex_edges;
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

/// Number of undirected edges of `after` that are not edges of `before` (e.g. the edges a
/// re-triangulation created). Cost O(#F + #V), no sort.
int count_new_edges(const std::vector<Face>& before, const std::vector<Face>& after);
/// Same from two topologies (their sorted edge lists): O(#E), no sort.
int count_new_edges(const MeshTopology& before, const MeshTopology& after);

}  // namespace vaultgraph::geometry
