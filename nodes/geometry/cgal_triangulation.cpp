// The CGAL side of triangulation.hpp: Regular_triangulation_2 for convex domains and the
// constrained Delaunay triangulation that seeds the flip algorithm on concave / holed
// domains. All CGAL triangulation headers live in this one translation unit.
#include <CGAL/Constrained_Delaunay_triangulation_2.h>
#include <CGAL/Exact_predicates_inexact_constructions_kernel.h>
#include <CGAL/Regular_triangulation_2.h>
#include <CGAL/Triangulation_face_base_with_info_2.h>
#include <CGAL/Triangulation_vertex_base_with_info_2.h>

#include <algorithm>
#include <list>

#include "geometry/triangulation.hpp"

namespace vaultgraph::geometry {

using K = CGAL::Exact_predicates_inexact_constructions_kernel;

std::vector<Face> canonical_faces(std::vector<Face> faces) {
  for (auto& f : faces) {
    while (f[0] > f[1] || f[0] > f[2])
      std::rotate(f.begin(), f.begin() + 1, f.end());
  }
  std::sort(faces.begin(), faces.end());
  return faces;
}

RegularFaces cgal_regular_faces(const VertexData<Point2>& p, const VertexData<double>& w) {
  using Vb0 = CGAL::Regular_triangulation_vertex_base_2<K>;
  using Vb = CGAL::Triangulation_vertex_base_with_info_2<int, K, Vb0>;
  using Fb = CGAL::Regular_triangulation_face_base_2<K>;
  using Tds = CGAL::Triangulation_data_structure_2<Vb, Fb>;
  using RT = CGAL::Regular_triangulation_2<K, Tds>;
  std::vector<std::pair<RT::Weighted_point, int>> wp;
  wp.reserve(p.size());
  for (std::size_t i = 0; i < p.size(); ++i)
    wp.emplace_back(RT::Weighted_point(RT::Bare_point(p[i].x(), p[i].y()), w[i]),
                    static_cast<int>(i));
  RT rt;
  rt.insert(wp.begin(), wp.end());  // spatial sort + info
  RegularFaces out;
  out.faces.reserve(rt.number_of_faces());
  std::vector<char> present(p.size(), 0);
  for (auto v = rt.finite_vertices_begin(); v != rt.finite_vertices_end(); ++v)
    present[v->info()] = 1;
  for (auto f = rt.finite_faces_begin(); f != rt.finite_faces_end(); ++f)
    out.faces.push_back({f->vertex(0)->info(), f->vertex(1)->info(), f->vertex(2)->info()});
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
