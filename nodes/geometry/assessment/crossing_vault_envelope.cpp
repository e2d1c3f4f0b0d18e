// Cross (groin) and pavilion (cloister) vault envelopes: two barrels of the same rise crossing
// at right angles over a rectangle. The cross vault is the higher of the two at every plan
// point (its sides are open arches, the groins run along the diagonals to the corners), the
// pavilion vault the lower (it springs from all four sides, the creases run along the
// diagonals up to the crown) -- as compas_tno's crossvault / pavillionvault shapes.
#include <cmath>

#include "geometry/assessment/arch_profile.hpp"
#include "geometry/assessment/parametric_envelopes.hpp"

namespace vaultgraph::geometry {

namespace {

class CrossingEnvelope final : public Envelope {
 public:
  CrossingEnvelope(const CrossingParams& p, bool higher)
      : higher_(higher),
        centre_(p.centre),
        e1_(std::cos(p.angle), std::sin(p.angle)),
        e2_(-e1_.y(), e1_.x()),
        zs_(p.springing),
        t_(p.thickness),
        across_x_(ArchProfile::from_span_and_rise(p.span_x / 2, p.rise, p.springing, p.thickness)),
        across_y_(ArchProfile::from_span_and_rise(p.span_y / 2, p.rise, p.springing, p.thickness)) {
  }

  std::string kind() const override { return higher_ ? "cross_vault" : "pavilion_vault"; }
  double middle(const Point2& p) const override {
    const double a = across_x_.middle(x(p)), b = across_y_.middle(y(p));
    return pick_first(a, b) ? a : b;
  }
  Point2 middle_gradient(const Point2& p) const override {
    const double a = across_x_.middle(x(p)), b = across_y_.middle(y(p));
    return pick_first(a, b) ? Point2(across_x_.slope(x(p)) * e1_)
                            : Point2(across_y_.slope(y(p)) * e2_);
  }
  double thickness(const Point2& p) const override {
    return across_x_.on_middle(x(p)) && across_y_.on_middle(y(p)) ? t_ : 0.0;
  }
  EnvelopeBounds bounds(const Point2& p, double s) const override {
    const EnvelopeBounds a = across_x_.bounds(x(p), s), b = across_y_.bounds(y(p), s);
    EnvelopeBounds r = a;  // each surface is the higher (lower) of the two barrels' surfaces
    if (!pick_first(a.lo, b.lo)) r.lo = b.lo, r.dlo_ds = b.dlo_ds, r.d2lo_ds2 = b.d2lo_ds2;
    if (!pick_first(a.hi, b.hi)) r.hi = b.hi, r.dhi_ds = b.dhi_ds, r.d2hi_ds2 = b.d2hi_ds2;
    return r;
  }
  bool contains(const Point2& p) const override {
    return std::abs(x(p)) <= across_x_.extrados_half_span(1.0) &&
           std::abs(y(p)) <= across_y_.extrados_half_span(1.0);
  }
  double springing_height() const override { return zs_; }
  std::vector<std::vector<Point2>> springing_outline(double spacing) const override {
    return {
        rectangle_loop(centre_, e1_, e2_, across_x_.half_span(), across_y_.half_span(), spacing)};
  }

 private:
  bool pick_first(double a, double b) const { return higher_ ? a >= b : a <= b; }
  double x(const Point2& p) const { return (p - centre_).dot(e1_); }
  double y(const Point2& p) const { return (p - centre_).dot(e2_); }
  bool higher_;
  Point2 centre_, e1_, e2_;
  double zs_, t_;
  ArchProfile across_x_, across_y_;
};

}  // namespace

std::shared_ptr<const Envelope> make_cross_vault_envelope(const CrossingParams& params) {
  return std::make_shared<CrossingEnvelope>(params, true);
}

std::shared_ptr<const Envelope> make_pavilion_vault_envelope(const CrossingParams& params) {
  return std::make_shared<CrossingEnvelope>(params, false);
}

}  // namespace vaultgraph::geometry
