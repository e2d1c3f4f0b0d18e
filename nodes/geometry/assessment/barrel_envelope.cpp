// The barrel vault envelope: the arch profile swept along a horizontal axis; also the plan
// rectangle loops the barrel and crossing vaults give PointSet.
#include <cmath>

#include "geometry/assessment/arch_profile.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"

namespace vaultgraph::geometry {

std::vector<Point2> rectangle_loop(const Point2& centre, const Point2& e1, const Point2& e2,
                                   double hx, double hy, double spacing) {
  const Point2 corners[4] = {centre - hx * e1 - hy * e2, centre + hx * e1 - hy * e2,
                             centre + hx * e1 + hy * e2, centre - hx * e1 + hy * e2};
  std::vector<Point2> loop;
  for (int k = 0; k < 4; ++k) {
    const Point2 &a = corners[k], &b = corners[(k + 1) % 4];
    const int n = std::max(1, static_cast<int>(std::ceil((b - a).norm() / spacing)));
    for (int i = 0; i < n; ++i)
      loop.push_back(a + (b - a) * (static_cast<double>(i) / n));
  }
  return loop;
}

namespace {

class BarrelEnvelope final : public Envelope {
 public:
  explicit BarrelEnvelope(const BarrelParams& p)
      : centre_(p.centre),
        along_(std::cos(p.axis_angle), std::sin(p.axis_angle)),
        across_(-along_.y(), along_.x()),
        half_length_(p.length / 2),
        zs_(p.springing),
        t_(p.thickness),
        profile_(ArchProfile::from_span_and_rise(p.span / 2, p.rise, p.springing, p.thickness)) {
    if (!(p.length > 0) || !std::isfinite(p.length))
      throw GeometryError("envelope: barrel length must be a positive number");
  }

  std::string kind() const override { return "barrel"; }
  double middle(const Point2& p) const override { return profile_.middle(across(p)); }
  Point2 middle_gradient(const Point2& p) const override {
    return profile_.slope(across(p)) * across_;
  }
  double thickness(const Point2& p) const override {
    return profile_.on_middle(across(p)) && along_ok(p) ? t_ : 0.0;
  }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    return profile_.bounds(across(p), s);
  }
  bool contains(const Point2& p) const override {
    return std::abs(across(p)) <= profile_.extrados_half_span(1.0) && along_ok(p);
  }
  double springing_height() const override { return zs_; }
  std::vector<std::vector<Point2>> springing_outline(double spacing) const override {
    return {rectangle_loop(centre_, along_, across_, half_length_, profile_.half_span(), spacing)};
  }

 private:
  double across(const Point2& p) const { return (p - centre_).dot(across_); }
  bool along_ok(const Point2& p) const {
    return std::abs((p - centre_).dot(along_)) <= half_length_;
  }
  Point2 centre_, along_, across_;
  double half_length_, zs_, t_;
  ArchProfile profile_;
};

}  // namespace

std::shared_ptr<const Envelope> make_barrel_envelope(const BarrelParams& params) {
  return std::make_shared<BarrelEnvelope>(params);
}

}  // namespace vaultgraph::geometry
