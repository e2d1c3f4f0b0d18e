// muparser wrapper (see expression.hpp).
#include "geometry/input/expression.hpp"

#include <muParser.h>

#include <cmath>

namespace vaultgraph::geometry {

struct Expression::Impl {
  mutable double x = 0.0, y = 0.0;
  mu::Parser parser;
};

std::unique_ptr<Expression::Impl> Expression::compile(const std::string& text) {
  // muparser reads up to a NUL: the rest would be ignored silently
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw GeometryError("expression contains a NUL character (at position " + std::to_string(nul) +
                        ")");
  auto impl = std::make_unique<Expression::Impl>();
  try {
    impl->parser.DefineVar("x", &impl->x);
    impl->parser.DefineVar("y", &impl->y);
    impl->parser.SetExpr(text);
    impl->parser.Eval();  // muparser parses lazily: force the syntax check now
  } catch (const mu::Parser::exception_type& e) {
    std::string msg = "expression '" + text + "': " + e.GetMsg();
    if (static_cast<int>(e.GetPos()) >= 0)
      msg += " (at position " + std::to_string(e.GetPos()) + ")";
    throw GeometryError(msg);
  }
  return impl;
}

Expression::Expression(const std::string& text) : text_(text), impl_(compile(text)) {}
Expression::Expression(const Expression& o) : text_(o.text_), impl_(compile(o.text_)) {}
Expression& Expression::operator=(const Expression& o) {
  if (this != &o) {
    text_ = o.text_;
    impl_ = compile(o.text_);
  }
  return *this;
}
Expression::~Expression() = default;

double Expression::eval_unchecked(double x, double y) const {
  impl_->x = x;
  impl_->y = y;
  try {
    return impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw GeometryError("expression '" + text_ + "': " + e.GetMsg());
  }
}

double Expression::operator()(double x, double y) const {
  const double v = eval_unchecked(x, y);
  if (!std::isfinite(v))
    throw GeometryError("expression '" + text_ + "' is not finite at " +
                        format_point(Point2(x, y)));
  return v;
}

VertexData<double> evaluate(const Expression& f, const VertexData<Point2>& points) {
  VertexData<double> v(points.size());
  for (std::size_t i = 0; i < points.size(); ++i) {
    v[i] = f.eval_unchecked(points[i].x(), points[i].y());
    if (!std::isfinite(v[i]))
      throw GeometryError("expression '" + f.text() + "' is not finite at point " +
                          std::to_string(i) + " " + format_point(points[i]));
  }
  return v;
}

}  // namespace vaultgraph::geometry
