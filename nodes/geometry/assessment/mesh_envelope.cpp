// Mesh envelopes (see mesh_envelope.hpp): piecewise-linear height fields over the plan.
#include "geometry/assessment/mesh_envelope.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "geometry/assessment/plan_locator.hpp"

namespace vaultgraph::geometry {

namespace {

/// z(p) linear on each triangle of a mesh, seen from above.
class HeightField {
 public:
  HeightField(const MeshData& mesh, const char* name) : mesh_(mesh) {
    if (mesh_.faces.empty())
      throw GeometryError(std::string("envelope: the ") + name + " mesh has no faces");
    for (const Point3& v : mesh_.vertices)
      plan_.push_back(v.head<2>());
    locator_ = std::make_unique<PlanLocator>(plan_, mesh_.faces);
    require_height_field(name);
  }
  /// false when no triangle lies below/above p
  bool at(const Point2& p, double& z, Point2* gradient = nullptr) const {
    const PlanHit h = locator_->locate(p);
    if (h.face < 0) return false;
    const Face& f = mesh_.faces[h.face];
    z = 0;
    for (int k = 0; k < 3; ++k)
      z += h.b[k] * mesh_.vertices[f[k]].z();
    if (gradient) {  // the plane through the corners: [b-a; c-a] grad = (z_b - z_a, z_c - z_a)
      const Point3 &a = mesh_.vertices[f[0]], &b = mesh_.vertices[f[1]], &c = mesh_.vertices[f[2]];
      const Point3 u = b - a, v = c - a;
      const double det = u.x() * v.y() - u.y() * v.x();  // non-zero: the triangle was located
      *gradient =
          Point2((u.z() * v.y() - v.z() * u.y()) / det, (u.x() * v.z() - v.x() * u.z()) / det);
    }
    return true;
  }
  /// Throws unless one triangle lies above each plan point: a triangle whose plan centroid
  /// lies in another one (two layers, a fold) would be hidden by the lowest-index one.
  void require_height_field(const char* name) const {
    for (int f = 0; f < static_cast<int>(mesh_.faces.size()); ++f) {
      const Face& face = mesh_.faces[f];
      const Point2 &a = plan_[face[0]], &b = plan_[face[1]], &c = plan_[face[2]];
      const Point2 u = b - a, v = c - a;
      const double edge2 = std::max({u.squaredNorm(), v.squaredNorm(), (c - b).squaredNorm()});
      if (std::abs(u.x() * v.y() - u.y() * v.x()) <= 1e-10 * edge2) continue;  // vertical
      const Point2 centroid = (a + b + c) / 3;
      const int other = locator_->locate(centroid).face;
      if (other != f)
        throw GeometryError(std::string("envelope: the ") + name +
                            " mesh is not a height field over the plan: its triangles " +
                            std::to_string(other) + " and " + std::to_string(f) + " overlap at " +
                            format_point(centroid));
    }
  }
  /// The plan positions of the vertices and their heights.
  const VertexData<Point2>& plan() const { return plan_; }
  const MeshData& mesh() const { return mesh_; }
  double lowest() const {
    double z = std::numeric_limits<double>::infinity();
    for (const Point3& v : mesh_.vertices)
      z = std::min(z, v.z());
    return z;
  }
  /// The boundary loops (edges in one triangle), resampled to `spacing`, counter-clockwise,
  /// the largest first.
  std::vector<std::vector<Point2>> boundary(double spacing) const {
    std::map<std::pair<int, int>, int> directed;
    for (const Face& f : mesh_.faces)
      for (int k = 0; k < 3; ++k)
        ++directed[{f[k], f[(k + 1) % 3]}];
    std::map<int, int> next;
    for (const auto& [e, n] : directed)
      if (!directed.count({e.second, e.first})) next[e.first] = e.second;
    std::vector<std::vector<Point2>> loops;
    while (!next.empty()) {
      std::vector<int> ids{next.begin()->first};
      for (int v = next.begin()->second; v != ids[0] && next.count(v); v = next.at(v))
        ids.push_back(v);
      for (int v : ids)
        next.erase(v);
      std::vector<Point2> loop;
      for (size_t i = 0; i < ids.size(); ++i) {
        const Point2 a = plan_[ids[i]], b = plan_[ids[(i + 1) % ids.size()]];
        const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
        for (int j = 0; j < n; ++j)
          loop.push_back(a + (b - a) * (static_cast<double>(j) / n));
      }
      if (signed_area(loop) < 0) std::reverse(loop.begin(), loop.end());
      loops.push_back(std::move(loop));
    }
    std::stable_sort(loops.begin(), loops.end(), [](const auto& a, const auto& b) {
      return std::abs(signed_area(a)) > std::abs(signed_area(b));
    });
    return loops;
  }

 private:
  static double signed_area(const std::vector<Point2>& loop) {
    double a = 0;
    for (size_t i = 0; i < loop.size(); ++i) {
      const Point2 &u = loop[i], &v = loop[(i + 1) % loop.size()];
      a += u.x() * v.y() - u.y() * v.x();
    }
    return a / 2;
  }
  MeshData mesh_;
  VertexData<Point2> plan_;
  std::unique_ptr<PlanLocator> locator_;
};

class TwoMeshEnvelope final : public Envelope {
 public:
  TwoMeshEnvelope(const MeshData& intrados, const MeshData& extrados, double springing)
      : intrados_(intrados, "intrados"), extrados_(extrados, "extrados") {
    zs_ = std::isnan(springing) ? extrados_.lowest() : springing;
    require_intrados_below_extrados();
  }
  std::string kind() const override { return "meshes"; }
  double middle(const Point2& p) const override {
    double lo, hi;
    return intrados_.at(p, lo) && extrados_.at(p, hi) ? (lo + hi) / 2 : zs_;
  }
  Point2 middle_gradient(const Point2& p) const override {
    double lo, hi;
    Point2 glo, ghi;
    if (!intrados_.at(p, lo, &glo) || !extrados_.at(p, hi, &ghi)) return Point2::Zero();
    return (glo + ghi) / 2;
  }
  double thickness(const Point2& p) const override {
    double lo, hi;
    if (!intrados_.at(p, lo) || !extrados_.at(p, hi)) return 0;
    return std::max(0.0, hi - lo) / std::sqrt(1 + middle_gradient(p).squaredNorm());
  }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    EnvelopeBounds b;
    b.lo = b.hi = zs_;
    double lo, hi;
    if (!extrados_.at(p, hi)) return b;
    if (!intrados_.at(p, lo)) {  // the springing ring: only the extrados is above p
      b.hi = zs_ + s * (hi - zs_), b.dhi_ds = hi - zs_;
      return b;
    }
    const double m = (lo + hi) / 2, half = (hi - lo) / 2;
    b.lo = m - s * half, b.hi = m + s * half, b.dlo_ds = -half, b.dhi_ds = half;
    return b;
  }
  bool contains(const Point2& p) const override {
    double z;
    return extrados_.at(p, z);
  }
  double springing_height() const override { return zs_; }
  std::vector<std::vector<Point2>> springing_outline(double spacing) const override {
    return intrados_.boundary(spacing);
  }

 private:
  /// At every vertex of either mesh above which the other one exists: z_intrados <= z_extrados
  /// (to 1e-9 of the larger height; swapped files fail here).
  void require_intrados_below_extrados() const {
    const auto check = [](const HeightField& mesh, const HeightField& other, bool is_intrados) {
      std::vector<bool> used(mesh.plan().size(), false);
      for (const Face& f : mesh.mesh().faces)
        for (int v : f)
          used[v] = true;
      for (std::size_t i = 0; i < mesh.plan().size(); ++i) {
        if (!used[i]) continue;
        const double z = mesh.mesh().vertices[i].z();
        double z_other;
        if (!other.at(mesh.plan()[i], z_other)) continue;
        const double lo = is_intrados ? z : z_other, hi = is_intrados ? z_other : z;
        if (lo > hi + 1e-9 * std::max({1.0, std::abs(lo), std::abs(hi)}))
          throw GeometryError("envelope: the intrados lies above the extrados at " +
                              format_point(mesh.plan()[i]) + " (z " + std::to_string(lo) + " > " +
                              std::to_string(hi) + ")");
      }
    };
    check(intrados_, extrados_, true);
    check(extrados_, intrados_, false);
  }
  HeightField intrados_, extrados_;
  double zs_ = 0;
};

class MiddleMeshEnvelope final : public Envelope {
 public:
  MiddleMeshEnvelope(const MeshData& middle, double thickness, double springing)
      : middle_(middle, "middle"), t_(thickness) {
    if (!(thickness > 0) || !std::isfinite(thickness))
      throw GeometryError("envelope: thickness must be a positive number");
    zs_ = std::isnan(springing) ? middle_.lowest() : springing;
  }
  std::string kind() const override { return "middle_mesh"; }
  double middle(const Point2& p) const override {
    double z;
    return middle_.at(p, z) ? z : zs_;
  }
  Point2 middle_gradient(const Point2& p) const override {
    double z;
    Point2 g;
    return middle_.at(p, z, &g) ? g : Point2::Zero();
  }
  double thickness(const Point2& p) const override { return contains(p) ? t_ : 0.0; }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    EnvelopeBounds b;
    b.lo = b.hi = zs_;
    double z;
    Point2 g;
    if (!middle_.at(p, z, &g)) return b;
    const double half = t_ / 2 * std::sqrt(1 + g.squaredNorm());  // vertical half extent
    b.hi = z + s * half, b.dhi_ds = half;
    if (z - s * half > zs_) b.lo = z - s * half, b.dlo_ds = -half;
    return b;
  }
  bool contains(const Point2& p) const override {
    double z;
    return middle_.at(p, z);
  }
  double springing_height() const override { return zs_; }
  std::vector<std::vector<Point2>> springing_outline(double spacing) const override {
    return middle_.boundary(spacing);
  }

 private:
  HeightField middle_;
  double t_, zs_ = 0;
};

}  // namespace

std::shared_ptr<const Envelope> make_mesh_envelope(const MeshData& intrados,
                                                   const MeshData& extrados, double springing) {
  return std::make_shared<TwoMeshEnvelope>(intrados, extrados, springing);
}

std::shared_ptr<const Envelope> make_middle_mesh_envelope(const MeshData& middle, double thickness,
                                                          double springing) {
  return std::make_shared<MiddleMeshEnvelope>(middle, thickness, springing);
}

}  // namespace vaultgraph::geometry
