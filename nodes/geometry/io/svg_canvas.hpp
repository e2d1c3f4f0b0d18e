// What the SVG pictures (svg_pictures.hpp) draw with: a panel that maps a box of 2D world
// coordinates onto a pixel rectangle at one uniform scale (y up, aspect kept), segments clipped
// to the panel (Liang-Barsky), round scale-bar lengths, a colour ramp, and the few SVG elements
// the pictures write (coordinates as %.6g). Everything a picture writes goes through a panel's
// clip or lies in a rectangle the picture laid out, so nothing is drawn outside the viewBox.
#pragma once

#include <Eigen/Geometry>
#include <ostream>
#include <string>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry::svg {

/// A pixel rectangle (SVG coordinates, y down).
struct Rect {
  double x = 0, y = 0, w = 0, h = 0;
};

class Panel {
 public:
  /// `world` (any size, a point too) fitted into `px`, centred, the same scale in x and y.
  Panel(const Eigen::AlignedBox2d& world, const Rect& px);
  Point2 to_px(const Point2& q) const;
  double px_per_unit() const { return scale_; }
  const Rect& rect() const { return px_; }
  /// Clips the pixel segment a-b to the panel; false when nothing of it is inside.
  bool clip(Point2& a, Point2& b) const;
  bool contains(const Point2& q_px) const;

 private:
  Eigen::AlignedBox2d world_;
  Rect px_;
  double scale_ = 1, offset_x_ = 0, offset_y_ = 0;
};

/// The largest 1, 2 or 5 x 10^k not above x (> 0): the length of a scale bar.
double round_down_125(double x);

/// Colour of t in [0, 1] on a blue - green - yellow - red ramp, as "#rrggbb".
std::string ramp_colour(double t);

/// <line> between pixel points as given (for laid-out legends), `attrs` written as is.
void segment(std::ostream& os, const Point2& a_px, const Point2& b_px, const std::string& attrs);
/// <line> between pixel points, `attrs` written as is (e.g. stroke="..."), when the segment
/// survives the panel's clip; returns whether it was written.
bool line(std::ostream& os, const Panel& panel, Point2 a_px, Point2 b_px, const std::string& attrs);
/// <text> at a pixel point; `text` must be XML-safe (no '<' or '&').
void text(std::ostream& os, double x, double y, const std::string& text,
          const std::string& attrs = "");
/// <rect> in pixels.
void rect(std::ostream& os, const Rect& r, const std::string& attrs);
/// <circle> in pixels.
void circle(std::ostream& os, const Point2& c, double radius, const std::string& attrs);

/// A number as %.3g text for captions.
std::string num(double x);

}  // namespace vaultgraph::geometry::svg
