// The paper's augmented edge-flip algorithm (Sec. 3.2) to a locally regular triangulation.
// Plain C++ over exact predicates (predicates.hpp); see triangulation.hpp for the steps.
#include <algorithm>
#include <deque>
#include <unordered_map>
#include <unordered_set>

#include "geometry/triangulation/predicates.hpp"
#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {
namespace {

std::uint64_t key(int u, int v) {  // directed
  return (static_cast<std::uint64_t>(static_cast<std::uint32_t>(u)) << 32) |
         static_cast<std::uint32_t>(v);
}
std::uint64_t ukey(int u, int v) {
  return u < v ? key(u, v) : key(v, u);
}

class FlipMesh {
 public:
  FlipMesh(const VertexData<Point2>& p, const VertexData<double>& w, std::vector<Face> faces,
           const std::vector<Edge>& fixed)
      : p_(p), w_(w), faces_(std::move(faces)), alive_(faces_.size(), 1) {
    half_.reserve(3 * faces_.size());
    for (int f = 0; f < static_cast<int>(faces_.size()); ++f) {
      if (orientation(p_[faces_[f][0]], p_[faces_[f][1]], p_[faces_[f][2]]) <= 0)
        throw GeometryError("initial face " + std::to_string(f) + " (" +
                            std::to_string(faces_[f][0]) + ", " + std::to_string(faces_[f][1]) +
                            ", " + std::to_string(faces_[f][2]) +
                            ") is not counter-clockwise (or is degenerate)");
      for (int k = 0; k < 3; ++k) {
        const int u = faces_[f][k], v = faces_[f][(k + 1) % 3];
        if (!half_.emplace(key(u, v), f).second)
          throw GeometryError("initial mesh: directed edge (" + std::to_string(u) + ", " +
                              std::to_string(v) + ") appears in two faces");
      }
    }
    for (const auto& e : fixed)
      fixed_.insert(ukey(e[0], e[1]));
    // the star of every vertex, for hidden-vertex removal and boundary tests
    for (int f = 0; f < static_cast<int>(faces_.size()); ++f)
      queue_all_edges(f);
  }

  /// Runs Steps 1-3. Returns the number of flips.
  void run() {
    const long max_ops = 50L * static_cast<long>(faces_.size()) + 100000;
    long ops = 0;
    for (;;) {
      // Step 1: flip flippable edges until none is left.
      while (!queue_.empty()) {
        const std::uint64_t e = queue_.front();
        queue_.pop_front();
        queued_.erase(e);
        const int a = static_cast<int>(e >> 32), b = static_cast<int>(e & 0xffffffffu);
        if (flip_if_flippable(a, b)) {
          if (++ops > max_ops)
            throw GeometryError("flip algorithm did not converge after " + std::to_string(ops) +
                                " flips");
        }
      }
      // Step 2: a non-regular edge with a concave quadrilateral: hide its concave corner.
      // Candidates are the edges Step 1 found non-regular but not flippable: an edge is
      // re-queued whenever one of its faces changes, so every edge that is non-regular now
      // was last examined in that state and recorded in stuck_.
      int v = -1, start = -1;
      while (v < 0 && !stuck_.empty()) {
        const std::uint64_t e = stuck_.front();
        stuck_.pop_front();
        v = hidden_candidate(static_cast<int>(e >> 32), static_cast<int>(e & 0xffffffffu), start);
      }
      if (v < 0) break;
      remove_vertex(v, start);
    }
    // Edges left non-regular (concave corner on the boundary): one final scan.
    nonregular_.clear();
    for (int f = 0; f < static_cast<int>(faces_.size()); ++f) {
      if (!alive_[f]) continue;
      for (int k = 0; k < 3; ++k) {
        const int a = faces_[f][k], b = faces_[f][(k + 1) % 3];
        int f1, f2, c, d;
        if (a < b && nonregular(a, b, f1, f2, c, d)) nonregular_.push_back({a, b});
      }
    }
  }

  FlipResult result() const {
    FlipResult r;
    r.flips = flips_;
    std::vector<char> used(p_.size(), 0);
    for (std::size_t f = 0; f < faces_.size(); ++f) {
      if (!alive_[f]) continue;
      r.faces.push_back(faces_[f]);
      for (int v : faces_[f])
        used[v] = 1;
    }
    r.faces = canonical_faces(std::move(r.faces));
    for (std::size_t i = 0; i < p_.size(); ++i)
      if (!used[i]) r.hidden.push_back(static_cast<int>(i));
    r.nonregular = nonregular_;
    std::sort(r.nonregular.begin(), r.nonregular.end());
    return r;
  }

 private:
  int face_of(int u, int v) const {  // face left of u->v, or -1
    const auto it = half_.find(key(u, v));
    return it == half_.end() ? -1 : it->second;
  }
  int third(int f, int u, int v) const {
    for (int x : faces_[f])
      if (x != u && x != v) return x;
    return -1;
  }
  void queue_edge(int u, int v) {
    const std::uint64_t k = ukey(u, v);
    if (queued_.insert(k).second) queue_.push_back(k);
  }
  void queue_all_edges(int f) {
    for (int k = 0; k < 3; ++k)
      queue_edge(faces_[f][k], faces_[f][(k + 1) % 3]);
  }
  // Non-regular: the edge is interior, not fixed, and d is strictly inside the power circle
  // of (a, b, c) (*1_ab < 0, Eq. 4). Sets f1 = (a, b, c), f2 = (b, a, d).
  bool nonregular(int a, int b, int& f1, int& f2, int& c, int& d) const {
    if (fixed_.count(ukey(a, b))) return false;
    f1 = face_of(a, b);
    f2 = face_of(b, a);
    if (f1 < 0 || f2 < 0) return false;
    c = third(f1, a, b);
    d = third(f2, a, b);
    return power_side(p_[a], w_[a], p_[b], w_[b], p_[c], w_[c], p_[d], w_[d]) > 0;
  }
  void set_face(int f, int u, int v, int x) {
    faces_[f] = {u, v, x};
    half_[key(u, v)] = f;
    half_[key(v, x)] = f;
    half_[key(x, u)] = f;
  }
  bool flip_if_flippable(int a, int b) {
    int f1, f2, c, d;
    if (!nonregular(a, b, f1, f2, c, d)) return false;
    // quad a, d, b, c (CCW) must be strictly convex: new faces (a, d, c), (d, b, c) CCW
    if (orientation(p_[a], p_[d], p_[c]) <= 0 || orientation(p_[d], p_[b], p_[c]) <= 0) {
      stuck_.push_back(ukey(a, b));
      return false;
    }
    half_.erase(key(a, b));
    half_.erase(key(b, a));
    set_face(f1, a, d, c);
    set_face(f2, d, b, c);
    ++flips_;
    queue_edge(a, d);
    queue_edge(d, b);
    queue_edge(b, c);
    queue_edge(c, a);
    return true;
  }
  // Star of v as CCW link polygon, walking from face `start`; empty when v is on the mesh
  // boundary (its fan is open).
  std::vector<int> link_from(int v, int start) const {
    std::vector<int> poly;
    if (start < 0) return poly;
    int f = start;
    do {
      Face F = faces_[f];
      while (F[0] != v)
        std::rotate(F.begin(), F.begin() + 1, F.end());
      poly.push_back(F[1]);
      f = face_of(v, F[2]);
      if (f < 0) return {};  // boundary vertex
      if (poly.size() > faces_.size()) return {};
    } while (f != start);
    return poly;
  }
  // Step 2 test of edge (a, b): if it is (still) non-regular with a concave quadrilateral,
  // return its concave corner when that is an interior vertex (start = one of its faces).
  int hidden_candidate(int a, int b, int& start) const {
    int f1, f2, c, d;
    if (!nonregular(a, b, f1, f2, c, d)) return -1;
    // f1 = (a, b, c) CCW and f2 = (b, a, d): the corner a is concave if (a, d, c) is not CCW
    if (orientation(p_[a], p_[d], p_[c]) <= 0 && !link_from(a, f1).empty()) {
      start = f1;
      return a;
    }
    if (orientation(p_[d], p_[b], p_[c]) <= 0 && !link_from(b, f1).empty()) {
      start = f1;
      return b;
    }
    return -1;
  }
  void remove_vertex(int v, int start) {
    const std::vector<int> poly = link_from(v, start);
    std::vector<int> star;
    for (std::size_t k = 0; k < poly.size(); ++k)
      star.push_back(face_of(v, poly[k]));
    for (int f : star) {
      for (int k = 0; k < 3; ++k)
        half_.erase(key(faces_[f][k], faces_[f][(k + 1) % 3]));
      alive_[f] = 0;
    }
    // ear clipping of the (star-shaped, simple) link polygon; reuse the freed face slots
    std::vector<int> ring = poly;
    std::size_t slot = 0;
    auto emit = [&](int a, int b, int c) {
      int f;
      if (slot < star.size() - 2) {
        f = star[slot++];
        alive_[f] = 1;
      } else {
        f = static_cast<int>(faces_.size());
        faces_.push_back({a, b, c});
        alive_.push_back(1);
      }
      set_face(f, a, b, c);
      queue_all_edges(f);
    };
    while (ring.size() > 3) {
      const std::size_t m = ring.size();
      bool clipped = false;
      for (std::size_t i = 0; i < m && !clipped; ++i) {
        const int a = ring[(i + m - 1) % m], b = ring[i], c = ring[(i + 1) % m];
        if (orientation(p_[a], p_[b], p_[c]) <= 0) continue;
        bool empty = true;
        for (std::size_t j = 0; j < m && empty; ++j) {
          const int q = ring[j];
          if (q == a || q == b || q == c) continue;
          if (orientation(p_[a], p_[b], p_[q]) >= 0 && orientation(p_[b], p_[c], p_[q]) >= 0 &&
              orientation(p_[c], p_[a], p_[q]) >= 0)
            empty = false;
        }
        if (!empty) continue;
        emit(a, b, c);
        ring.erase(ring.begin() + static_cast<long>(i));
        clipped = true;
      }
      if (!clipped)
        throw GeometryError("cannot re-triangulate the hole left by hidden vertex " +
                            std::to_string(v));
    }
    emit(ring[0], ring[1], ring[2]);
  }

  const VertexData<Point2>& p_;
  const VertexData<double>& w_;
  std::vector<Face> faces_;
  std::vector<char> alive_;
  std::unordered_map<std::uint64_t, int> half_;
  std::unordered_set<std::uint64_t> fixed_;
  std::deque<std::uint64_t> queue_;
  std::deque<std::uint64_t> stuck_;  // non-regular, non-flippable edges seen in Step 1
  std::unordered_set<std::uint64_t> queued_;
  std::vector<Edge> nonregular_;
  int flips_ = 0;
};

}  // namespace

FlipResult regular_flips(const VertexData<Point2>& p, const VertexData<double>& w,
                         const std::vector<Face>& faces, const std::vector<Edge>& fixed_edges) {
  FlipMesh mesh(p, w, faces, fixed_edges);
  mesh.run();
  return mesh.result();
}

}  // namespace vaultgraph::geometry
