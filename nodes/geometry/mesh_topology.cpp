// Mesh connectivity (see mesh_topology.hpp).
#include "geometry/mesh_topology.hpp"

#include <algorithm>

namespace vaultgraph::geometry {

int MeshTopology::find_edge(int i, int j) const {
  for (std::size_t k = 0; k < vertex_neighbors[i].size(); ++k)
    if (vertex_neighbors[i][k] == j) return vertex_edges[i][k];
  return -1;
}

MeshTopology build_topology(int nv, const std::vector<Face>& faces) {
  MeshTopology t;
  t.num_vertices = nv;
  t.faces = faces;
  // Directed half-edges (u, v, face), sorted by undirected key: twins become neighbours.
  struct Half {
    int lo, hi, f;
    bool forward;  // u < v
  };
  std::vector<Half> h;
  h.reserve(3 * faces.size());
  for (int f = 0; f < static_cast<int>(faces.size()); ++f) {
    for (int k = 0; k < 3; ++k) {
      const int u = faces[f][k], v = faces[f][(k + 1) % 3];
      if (u < 0 || u >= nv || v < 0 || v >= nv || u == v)
        throw GeometryError("face " + std::to_string(f) + " has an invalid vertex index");
      h.push_back({std::min(u, v), std::max(u, v), f, u < v});
    }
  }
  std::sort(h.begin(), h.end(), [](const Half& a, const Half& b) {
    return a.lo < b.lo || (a.lo == b.lo && (a.hi < b.hi || (a.hi == b.hi && a.f < b.f)));
  });
  for (std::size_t k = 0; k < h.size();) {
    std::size_t m = k + 1;
    while (m < h.size() && h[m].lo == h[k].lo && h[m].hi == h[k].hi) ++m;
    const std::string name = "(" + std::to_string(h[k].lo) + ", " + std::to_string(h[k].hi) + ")";
    if (m - k > 2) throw GeometryError("edge " + name + " has more than two faces");
    std::array<int, 2> ef{-1, -1};
    for (std::size_t q = k; q < m; ++q) {
      int& slot = ef[h[q].forward ? 0 : 1];
      if (slot >= 0)
        throw GeometryError("edge " + name + ": its two faces have the same orientation");
      slot = h[q].f;
    }
    t.edges.push_back({h[k].lo, h[k].hi});
    t.edge_faces.push_back(ef);
    k = m;
  }
  // Rings: around i, face (i, a, b) is followed CCW by the face left of i->b.
  t.vertex_faces.assign(nv, {});
  t.vertex_neighbors.assign(nv, {});
  t.vertex_edges.assign(nv, {});
  t.on_boundary.assign(nv, false);
  t.isolated.assign(nv, true);
  std::vector<std::vector<int>> incident(nv);
  for (int f = 0; f < static_cast<int>(faces.size()); ++f)
    for (int k = 0; k < 3; ++k) incident[faces[f][k]].push_back(f);
  for (int e = 0; e < t.num_edges(); ++e)
    if (t.is_boundary_edge(e)) t.on_boundary[t.edges[e][0]] = t.on_boundary[t.edges[e][1]] = true;

  auto rotate_to = [&](int f, int i) {  // face f as (i, a, b)
    Face F = faces[f];
    while (F[0] != i) std::rotate(F.begin(), F.begin() + 1, F.end());
    return F;
  };
  // left face of directed u->v, looked up among faces of u
  auto left_of = [&](int u, int v) {
    for (int f : incident[u]) {
      const Face F = rotate_to(f, u);
      if (F[1] == v) return f;
    }
    return -1;
  };
  for (int i = 0; i < nv; ++i) {
    if (incident[i].empty()) continue;
    t.isolated[i] = false;
    // start: a face whose incoming edge (b -> i side) has no twin, else any face
    int start = incident[i].front();
    for (int f : incident[i]) {
      const Face F = rotate_to(f, i);
      if (left_of(F[1], i) < 0) {  // edge i-a has no face on its right: boundary
        start = f;
        break;
      }
    }
    std::vector<int>& ring = t.vertex_faces[i];
    std::vector<int>& nb = t.vertex_neighbors[i];
    int f = start;
    nb.push_back(rotate_to(f, i)[1]);
    while (f >= 0) {
      ring.push_back(f);
      const Face F = rotate_to(f, i);
      const int next = left_of(i, F[2]);
      if (next == start) break;
      nb.push_back(F[2]);
      if (ring.size() > incident[i].size())
        throw GeometryError("vertex " + std::to_string(i) + " is non-manifold");
      f = next;
    }
    if (ring.size() != incident[i].size())
      throw GeometryError("vertex " + std::to_string(i) +
                          " is non-manifold: its faces form more than one fan");
    for (int j : nb) {
      // binary search in sorted edge list
      const Edge key{std::min(i, j), std::max(i, j)};
      const auto it = std::lower_bound(t.edges.begin(), t.edges.end(), key);
      t.vertex_edges[i].push_back(static_cast<int>(it - t.edges.begin()));
    }
  }
  return t;
}

std::vector<std::vector<int>> boundary_loops(const MeshTopology& t) {
  // next[u] = v for boundary edge u->v with the mesh on its left
  std::vector<int> next(t.num_vertices, -1);
  for (int e = 0; e < t.num_edges(); ++e) {
    if (!t.is_boundary_edge(e)) continue;
    const auto [i, j] = t.edges[e];
    if (t.edge_faces[e][0] >= 0)
      next[i] = j;
    else
      next[j] = i;
  }
  std::vector<std::vector<int>> loops;
  std::vector<char> done(t.num_vertices, 0);
  for (int s = 0; s < t.num_vertices; ++s) {
    if (next[s] < 0 || done[s]) continue;
    std::vector<int> loop;
    for (int v = s; !done[v]; v = next[v]) {
      done[v] = 1;
      loop.push_back(v);
      if (next[v] < 0) break;
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}

}  // namespace vaultgraph::geometry
