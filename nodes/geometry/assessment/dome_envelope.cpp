// The spherical dome envelope: the arch profile turned about the vertical axis through its
// centre (intrados and extrados concentric spheres of radius R -+ s t / 2).
#include <cmath>

#include "geometry/assessment/arch_profile.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"

namespace vaultgraph::geometry {

namespace {

class DomeEnvelope final : public Envelope {
 public:
  explicit DomeEnvelope(const DomeParams& p)
      : centre_(p.centre),
        zs_(p.springing),
        t_(p.thickness),
        profile_(ArchProfile::from_radius_and_rise(p.radius, p.rise, p.springing, p.thickness)) {}

  std::string kind() const override { return "dome"; }
  double middle(const Point2& p) const override { return profile_.middle(rho(p)); }
  Point2 middle_gradient(const Point2& p) const override {
    const double r = rho(p);  // grad z_m = z_m'(rho) (p - c) / rho
    return r > 0 ? Point2(profile_.slope(r) * (p - centre_) / r) : Point2::Zero();
  }
  double thickness(const Point2& p) const override { return profile_.on_middle(rho(p)) ? t_ : 0.0; }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    return profile_.bounds(rho(p), s);
  }
  bool contains(const Point2& p) const override {
    return rho(p) <= profile_.extrados_half_span(1.0);
  }
  double springing_height() const override { return zs_; }
  std::vector<std::vector<Point2>> springing_outline(double spacing) const override {
    const double a = profile_.half_span();
    const int n = std::max(8, static_cast<int>(std::ceil(2 * M_PI * a / spacing)));
    std::vector<Point2> loop;
    for (int k = 0; k < n; ++k) {
      const double phi = 2 * M_PI * k / n;
      loop.push_back(centre_ + a * Point2(std::cos(phi), std::sin(phi)));
    }
    return {loop};
  }

 private:
  double rho(const Point2& p) const { return (p - centre_).norm(); }
  Point2 centre_;
  double zs_, t_;
  ArchProfile profile_;
};

}  // namespace

std::shared_ptr<const Envelope> make_dome_envelope(const DomeParams& params) {
  return std::make_shared<DomeEnvelope>(params);
}

}  // namespace vaultgraph::geometry
