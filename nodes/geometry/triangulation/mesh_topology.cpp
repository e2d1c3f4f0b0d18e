// Mesh connectivity (see mesh_topology.hpp).
#include "geometry/triangulation/mesh_topology.hpp"

#include <algorithm>
#include <cstdint>

#include "geometry/core/bucket_sort.hpp"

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
  const int nf = static_cast<int>(faces.size());
  for (int f = 0; f < nf; ++f)
    for (int k = 0; k < 3; ++k) {
      const int u = faces[f][k], v = faces[f][(k + 1) % 3];
      if (u < 0 || u >= nv || v < 0 || v >= nv || u == v)
        throw GeometryError("face " + std::to_string(f) + " has an invalid vertex index");
    }
  // Incident corners in CSR form: for vertex i, entries (a, f, b) of faces rotated to
  // (i, a, b); the face of corner (a, f, b) at i is the face left of i->a. No global sort.
  std::vector<int> start_of(nv + 1, 0);
  for (const Face& F : faces)
    for (int v : F)
      ++start_of[v + 1];
  for (int i = 0; i < nv; ++i)
    start_of[i + 1] += start_of[i];
  struct Corner {
    int a, f, b;
  };
  std::vector<Corner> corner(3 * faces.size());
  {
    std::vector<int> fill(start_of.begin(), start_of.end() - 1);
    for (int f = 0; f < nf; ++f)
      for (int k = 0; k < 3; ++k)
        corner[fill[faces[f][k]]++] = {faces[f][(k + 1) % 3], f, faces[f][(k + 2) % 3]};
  }
  // face left of u->v (unique, else an error is raised below), or -1
  auto left_face = [&](int u, int v, int* count) {
    int f = -1, c = 0;
    for (int k = start_of[u]; k < start_of[u + 1]; ++k)
      if (corner[k].a == v) f = corner[k].f, ++c;
    if (count) *count = c;
    return f;
  };
  // Edges: for u ascending, its neighbours v > u ascending (lexicographic order).
  std::vector<int> edge_start(nv + 1, 0);  // edges with lower vertex u: [edge_start[u], ..[u+1])
  t.edges.reserve(3 * faces.size() / 2 + nv);
  t.edge_faces.reserve(t.edges.capacity());
  std::vector<int> nbrs;
  for (int u = 0; u < nv; ++u) {
    edge_start[u] = static_cast<int>(t.edges.size());
    nbrs.clear();
    for (int k = start_of[u]; k < start_of[u + 1]; ++k) {
      if (corner[k].a > u) nbrs.push_back(corner[k].a);
      if (corner[k].b > u) nbrs.push_back(corner[k].b);
    }
    std::sort(nbrs.begin(), nbrs.end());
    nbrs.erase(std::unique(nbrs.begin(), nbrs.end()), nbrs.end());
    for (int v : nbrs) {
      int nl = 0, nr = 0;
      const int fl = left_face(u, v, &nl), fr = left_face(v, u, &nr);
      if (nl > 1 || nr > 1) {
        const std::string name = "(" + std::to_string(u) + ", " + std::to_string(v) + ")";
        throw GeometryError(nl + nr > 2 ? "edge " + name + " has more than two faces"
                                        : "edge " + name +
                                              ": its two faces have the same "
                                              "orientation");
      }
      t.edges.push_back({u, v});
      t.edge_faces.push_back({fl, fr});
    }
  }
  edge_start[nv] = static_cast<int>(t.edges.size());
  auto edge_index = [&](int i, int j) {
    const int u = std::min(i, j), v = std::max(i, j);
    for (int e = edge_start[u]; e < edge_start[u + 1]; ++e)
      if (t.edges[e][1] == v) return e;
    return -1;
  };

  // Rings: around i, face (i, a, b) is followed CCW by the face left of i->b.
  t.vertex_faces.reserve(nv, 3 * faces.size());
  t.vertex_neighbors.reserve(nv, 3 * faces.size() + nv);
  t.vertex_edges.reserve(nv, 3 * faces.size() + nv);
  t.on_boundary.assign(nv, false);
  t.isolated.assign(nv, true);
  for (int e = 0; e < t.num_edges(); ++e)
    if (t.is_boundary_edge(e)) t.on_boundary[t.edges[e][0]] = t.on_boundary[t.edges[e][1]] = true;

  // corner of u whose face is left of u->v, or nullptr
  auto left_of = [&](int u, int v) -> const Corner* {
    for (int k = start_of[u]; k < start_of[u + 1]; ++k)
      if (corner[k].a == v) return &corner[k];
    return nullptr;
  };
  std::vector<int> ring, nb;
  for (int i = 0; i < nv; ++i) {
    t.vertex_faces.start_list();
    t.vertex_neighbors.start_list();
    t.vertex_edges.start_list();
    const int deg = start_of[i + 1] - start_of[i];
    if (deg == 0) continue;
    t.isolated[i] = false;
    // start: a corner whose edge i-a has no face on its right (boundary), else the first
    const Corner* first = &corner[start_of[i]];
    for (int k = start_of[i]; k < start_of[i + 1] && t.on_boundary[i]; ++k)
      if (!left_of(corner[k].a, i)) {
        first = &corner[k];
        break;
      }
    ring.clear();
    nb.clear();
    nb.push_back(first->a);
    for (const Corner* c = first; c;) {
      ring.push_back(c->f);
      const Corner* next = left_of(i, c->b);
      if (next == first) break;
      nb.push_back(c->b);
      if (static_cast<int>(ring.size()) > deg)
        throw GeometryError("vertex " + std::to_string(i) + " is non-manifold");
      c = next;
    }
    if (static_cast<int>(ring.size()) != deg)
      throw GeometryError("vertex " + std::to_string(i) +
                          " is non-manifold: its faces form more than one fan");
    for (int f : ring)
      t.vertex_faces.push(f);
    for (int j : nb) {
      t.vertex_neighbors.push(j);
      t.vertex_edges.push(edge_index(i, j));
    }
  }
  return t;
}

// Loops from next[u] = v for every boundary edge u->v with the mesh on its left.
static std::vector<std::vector<int>> loops_from_next(const std::vector<int>& next) {
  const int nv = static_cast<int>(next.size());
  std::vector<std::vector<int>> loops;
  std::vector<char> done(nv, 0);
  for (int s = 0; s < nv; ++s) {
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

std::vector<std::vector<int>> boundary_loops(const MeshTopology& t) {
  std::vector<int> next(t.num_vertices, -1);
  for (int e = 0; e < t.num_edges(); ++e) {
    if (!t.is_boundary_edge(e)) continue;
    const auto [i, j] = t.edges[e];
    if (t.edge_faces[e][0] >= 0)
      next[i] = j;
    else
      next[j] = i;
  }
  return loops_from_next(next);
}

std::vector<std::vector<int>> boundary_loops(int nv, const std::vector<Face>& faces) {
  // outgoing directed edges u->v per vertex (CSR); u->v is a boundary edge iff v has no v->u
  std::vector<int> start(nv + 1, 0);
  for (const Face& F : faces)
    for (int v : F)
      ++start[v + 1];
  for (int i = 0; i < nv; ++i)
    start[i + 1] += start[i];
  std::vector<int> out(3 * faces.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const Face& F : faces)
      for (int k = 0; k < 3; ++k)
        out[fill[F[k]]++] = F[(k + 1) % 3];
  }
  std::vector<int> next(nv, -1);
  for (int u = 0; u < nv; ++u)
    for (int k = start[u]; k < start[u + 1]; ++k) {
      const int v = out[k];
      bool twin = false;
      for (int q = start[v]; q < start[v + 1] && !twin; ++q)
        twin = out[q] == u;
      if (!twin) next[u] = v;
    }
  return loops_from_next(next);
}

// elements of the sorted range a that are not in the sorted range b
template <class T>
static int count_missing(const std::vector<T>& a, const std::vector<T>& b) {
  int n = 0;
  auto it = b.begin();
  for (const T& e : a) {
    it = std::lower_bound(it, b.end(), e);
    n += it == b.end() || *it != e;
  }
  return n;
}

int count_new_edges(const std::vector<Face>& before, const std::vector<Face>& after) {
  // each vertex's neighbours in `before` (duplicates kept), and the edges of `after` from
  // their smaller end; then per vertex u: mark u's old neighbours, count the distinct new
  // ones among the larger ends of u's edges in `after`
  int n = 0;
  for (const auto* faces : {&before, &after})
    for (const Face& F : *faces)
      for (int v : F)
        n = std::max(n, v + 1);
  std::vector<int> key, value, old_start, old_to, new_start, new_to;
  for (const Face& F : before)
    for (int i = 0; i < 3; ++i) {
      const int a = F[i], b = F[(i + 1) % 3];
      key.insert(key.end(), {a, b});
      value.insert(value.end(), {b, a});
    }
  bucket_sort(n, key, value, old_start, old_to);
  key.clear();
  value.clear();
  for (const Face& F : after)
    for (int i = 0; i < 3; ++i) {
      key.push_back(std::min(F[i], F[(i + 1) % 3]));
      value.push_back(std::max(F[i], F[(i + 1) % 3]));
    }
  bucket_sort(n, key, value, new_start, new_to);
  std::vector<int> old_mark(n, -1), seen(n, -1);
  int count = 0;
  for (int u = 0; u < n; ++u) {
    for (int k = old_start[u]; k < old_start[u + 1]; ++k)
      old_mark[old_to[k]] = u;
    for (int k = new_start[u]; k < new_start[u + 1]; ++k) {
      const int v = new_to[k];
      if (seen[v] == u) continue;
      seen[v] = u;
      count += old_mark[v] != u;
    }
  }
  return count;
}

int count_new_edges(const MeshTopology& before, const MeshTopology& after) {
  return count_missing(after.edges, before.edges);  // both sorted lexicographically
}

}  // namespace vaultgraph::geometry
