// A muparser formula over named variables ("span/5 + a*b" in span, a, b): the Expression
// value node. Unlike Expression (f(x, y) over points) its variables are chosen by the caller.
#pragma once

#include <memory>
#include <string>
#include <vector>

namespace vaultgraph::geometry {

/// A compiled formula. The constructor checks the syntax and that every name the formula uses
/// is one of `variables` (or a muparser constant / function: _pi, _e, sin, sqrt, rint, ...); a
/// problem throws GeometryError naming the 0-based position in the text ("formula 'span/5 +
/// c': unexpected token "c" found at position 9; its variables are span, a").
/// Evaluation is not thread-safe; copy per thread instead.
class Formula {
 public:
  Formula(const std::string& text, std::vector<std::string> variables);
  Formula(const Formula& other);
  ~Formula();

  /// The value for `values` (one per variable, in the constructor's order). Throws
  /// GeometryError when the result is NaN or infinite ("formula 'a/b' is not finite for
  /// a = 1, b = 0").
  double operator()(const std::vector<double>& values) const;

  /// Why `text` is not a formula in any variables (syntax only), or "" when it is one.
  static std::string syntaxProblem(const std::string& text);

  const std::string& text() const { return text_; }
  const std::vector<std::string>& variables() const { return variables_; }

 private:
  struct Impl;
  std::string text_;
  std::vector<std::string> variables_;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vaultgraph::geometry
