// The CGAL side of triangulation.hpp: Regular_triangulation_2 for convex domains and the
// constrained Delaunay triangulation that seeds the flip algorithm on concave / holed
// domains. All CGAL triangulation headers live in this one translation unit.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Spatial_sort_traits_adapter_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>
#include <CGAL/spatial_sort.h>

#include <algorithm>
#include <list>

#include "geometry/triangulation/triangulation.hpp"

namespace vaultgraph::geometry {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<Face> canonical_faces(std::vector<Face> faces) {
  // rotate each face to start at its smallest index, then order by (f0, f1, f2): a counting
  // sort by f0 (O(F), faces per bucket ~ 2) and a small sort inside each bucket
  int nv = 0;
  bool negative = false;
  for (auto& f : faces) {
    while (f[0] > f[1] || f[0] > f[2])
      std::rotate(f.begin(), f.begin() + 1, f.end());
    nv = std::max(nv, f[0] + 1);
    negative = negative || f[0] < 0;
  }
  if (negative) {  // not vertex indices: plain sort, same order
    std::sort(faces.begin(), faces.end());
    return faces;
  }
  if (faces.empty()) return faces;
  std::vector<int> start(static_cast<std::size_t>(nv) + 1, 0);
  for (const auto& f : faces)
    ++start[f[0] + 1];
  for (int i = 0; i < nv; ++i)
    start[i + 1] += start[i];
  std::vector<Face> out(faces.size());
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (const auto& f : faces)
      out[fill[f[0]]++] = f;
  }
  for (int i = 0; i < nv; ++i)
    if (start[i + 1] - start[i] > 1) std::sort(out.begin() + start[i], out.begin() + start[i + 1]);
  return out;
}

namespace {
// Bare point of a (weighted point, index) pair, for spatial sorting the pairs in place.
template <class RT>
struct BarePointOfPair {
  using key_type = std::pair<typename RT::Weighted_point, int>;
  using value_type = typename RT::Bare_point;
  using reference = const value_type&;
  using category = boost::readable_property_map_tag;
  friend reference get(const BarePointOfPair&, const key_type& k) { return k.first.point(); }
};
}  // namespace

RegularFaces cgal_regular_faces(const VertexData<Point2>& p, const VertexData<double>& w) {
  using Vb0 = CGAL::Regular_triangulation_vertex_base_2<K>;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K, Vb0>;
  using Fb = CGAL::Regular_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using RT = CGAL::Regular_triangulation_2<K, Tds>;
  RegularFaces out;
  std::vector<char> present(p.size(), 0);
  {
    // What RT::insert(first, last) does for bare points (spatial sort, then insertion with
    // the previous vertex's face as hint), on (point, index) pairs sorted in place. CGAL's
    // own insert-with-info sorts an index array through an indirection and copies the
    // points and infos into three more arrays, ~0.3 s more at 1e6 points.
    std::vector<std::pair<RT::Weighted_point, int>> wp;
    wp.reserve(p.size());
    for (std::size_t i = 0; i < p.size(); ++i)
      wp.emplace_back(RT::Weighted_point(RT::Bare_point(p[i].x(), p[i].y()), w[i]),
                      static_cast<int>(i));
    CGAL::spatial_sort(wp.begin(), wp.end(),
                       CGAL::Spatial_sort_traits_adapter_2<K, BarePointOfPair<RT>>());
    RT rt;
    RT::Face_handle hint;
    for (const auto& [q, i] : wp) {
      const RT::Vertex_handle v = rt.insert(q, hint);
      if (v != RT::Vertex_handle()) {
        v->info() = i;
        hint = v->face();
      }
    }
    out.faces.reserve(rt.number_of_faces());
    for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
      present[v->info()] = 1;
    for (auto f = rt.finite_faces_begin(); f != rt.finite_faces_end(); ++f)
      out.faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
    // hull: the finite edge of each infinite face, directed as in the finite face across it
    // (u -> v with the mesh on the left), chained from the smallest index
    std::vector<std::pair<int, int>> next;  // (u, v)
    auto fc = rt.incident_faces(rt.infinite_vertex()), done = fc;
    if (fc != nullptr) do {
        const int i = fc->index(rt.infinite_vertex());
        next.emplace_back(fc->vertex(RT::cw(i))->info(), fc->vertex(RT::ccw(i))->info());
      } while (++fc != done);
    std::sort(next.begin(), next.end());
    if (!next.empty()) {
      int v = next.front().first;
      for (std::size_t k = 0; k < next.size(); ++k) {
        out.hull.push_back(v);
        const auto it = std::lower_bound(next.begin(), next.end(), std::make_pair(v, -1));
        if (it == next.end() || it->first != v) break;
        v = it->second;
        if (v == out.hull.front()) break;
      }
    }
  }  // the CGAL triangulation is freed here; the sort below reuses its memory
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!present[i]) out.hidden.push_back(static_cast<int>(i));
  out.faces = canonical_faces(std::move(out.faces));
  return out;
}

std::vector<Face> constrained_delaunay_faces(const PointSet& ps) {
  struct FaceInfo {
    int nesting = -1;
  };
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K>;
  using Fb0 = CGAL::Constrained_triangulation_face_base_2<K>;
  using Fb = CGAL::Triangulation_face_base_with_info_2<FaceInfo, K, Fb0>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using Itag = CGAL::No_constraint_intersection_requiring_constructions_tag;
  using CDT = CGAL::Constrained_Delaunay_triangulation_2<K, Tds, Itag>;

  CDT cdt;
  std::vector<CDT::Vertex_handle> vh(ps.points.size());
  for (std::size_t i = 0; i < ps.points.size(); ++i) {
    vh[i] = cdt.insert(CDT::Point(ps.points[i].x(), ps.points[i].y()));
    vh[i]->info() = static_cast<int>(i);
  }
  for (std::size_t l = 0; l < ps.loops.size(); ++l) {
    const auto& L = ps.loops[l];
    for (std::size_t k = 0; k < L.size(); ++k) {
      const int a = L[k], b = L[(k + 1) % L.size()];
      try {
        cdt.insert_constraint(vh[a], vh[b]);
      } catch (const std::exception&) {
        throw GeometryError("boundary loop " + std::to_string(l) + " edge (" + std::to_string(a) +
                            ", " + std::to_string(b) + ") crosses another boundary edge");
      }
    }
  }
  // Mark nesting depth by flood fill across constraints (CGAL's polygon-with-holes recipe).
  std::list<CDT::Edge> border;
  auto flood = [&](CDT::Face_handle start, int level) {
    std::list<CDT::Face_handle> queue{start};
    while (!queue.empty()) {
      CDT::Face_handle f = queue.front();
      queue.pop_front();
      if (f->info().nesting != -1) continue;
      f->info().nesting = level;
      for (int i = 0; i < 3; ++i) {
        CDT::Edge e(f, i);
        CDT::Face_handle n = f->neighbor(i);
        if (n->info().nesting == -1) {
          if (cdt.is_constrained(e))
            border.push_back(e);
          else
            queue.push_back(n);
        }
      }
    }
  };
  flood(cdt.infinite_face(), 0);
  while (!border.empty()) {
    CDT::Edge e = border.front();
    border.pop_front();
    CDT::Face_handle n = e.first->neighbor(e.second);
    if (n->info().nesting == -1) flood(n, e.first->info().nesting + 1);
  }
  if (cdt.number_of_vertices() != ps.points.size())
    throw GeometryError("constrained triangulation lost vertices (duplicate points?)");
  std::vector<Face> faces;
  std::vector<char> used(ps.points.size(), 0);
  for (auto f = cdt.finite_faces_begin(); f != cdt.finite_faces_end(); ++f) {
    if (f->info().nesting % 2 != 1) continue;
    Face F{f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()};
    for (int v : F)
      used[v] = 1;
    faces.push_back(F);
  }
  for (std::size_t i = 0; i < ps.points.size(); ++i)
    if (!used[i])
      throw GeometryError("point " + std::to_string(i) + " " + format_point(ps.points[i]) +
                          " lies outside the domain (outside the outer loop or inside a hole)");
  return canonical_faces(std::move(faces));
}

}  // namespace vaultgraph::geometry
