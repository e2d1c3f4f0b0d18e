// Scalar expressions f(x, y) through muparser: weights w(x, y), stress potentials Phi(x, y),
// support heights z(x, y), pressures f(x, y). Compile once, evaluate many times.
#pragma once

#include <memory>
#include <string>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

/// A compiled expression in the variables x and y (muparser syntax: + - * / ^, sin, exp,
/// sqrt, pi, _e, ...). The constructor parses and checks the text; a syntax error or an
/// unknown name throws GeometryError("expression 'x^': unexpected end of expression at
/// position 2 ..."), naming the 0-based position in the text.
/// Evaluation is not thread-safe (muparser binds x, y by address); copy per thread instead.
class Expression {
 public:
  explicit Expression(const std::string& text);
  Expression(const Expression& other);
  Expression& operator=(const Expression& other);
  ~Expression();

  /// f(x, y). Throws GeometryError when the result is NaN or infinite, naming the point.
  double operator()(double x, double y) const;
  double operator()(const Point2& p) const { return (*this)(p.x(), p.y()); }
  /// f(x, y) without the finiteness check.
  double eval_unchecked(double x, double y) const;

  const std::string& text() const { return text_; }

 private:
  struct Impl;
  static std::unique_ptr<Impl> compile(const std::string& text);
  std::string text_;
  std::unique_ptr<Impl> impl_;
};

/// f(p_i) for every point, checked finite ("expression 'log(x)' is not finite at point 3 ...").
VertexData<double> evaluate(const Expression& f, const VertexData<Point2>& points);

}  // namespace vaultgraph::geometry
