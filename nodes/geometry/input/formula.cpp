// muparser formulas over named variables (see formula.hpp).
#include "geometry/input/formula.hpp"

#include <muParser.h>

#include <algorithm>
#include <cmath>
#include <deque>
#include <sstream>

#include "geometry/core/types.hpp"

namespace vaultgraph::geometry {

namespace {
std::string joined(const std::vector<std::string>& names) {
  std::string out;
  for (const std::string& n : names)
    out += (out.empty() ? "" : ", ") + n;
  return out.empty() ? "(none)" : out;
}

std::string located(const std::string& text, const mu::Parser::exception_type& e) {
  std::string msg = "formula '" + text + "': " + e.GetMsg();
  if (static_cast<int>(e.GetPos()) >= 0 && msg.find("position") == std::string::npos)
    msg += " (at position " + std::to_string(e.GetPos()) + ")";
  return msg;
}

void rejectNul(const std::string& text) {
  // muparser reads up to a NUL: the rest would be ignored silently
  if (const auto nul = text.find('\0'); nul != std::string::npos)
    throw GeometryError("formula contains a NUL character (at position " + std::to_string(nul) +
                        ")");
}

/// muparser's variable factory for syntaxProblem: every unknown name becomes a variable.
double* anyVariable(const char*, void* storage) {
  auto* cells = static_cast<std::deque<double>*>(storage);
  cells->push_back(1.0);
  return &cells->back();
}
}  // namespace

struct Formula::Impl {
  std::vector<double> values;  ///< bound by address: muparser reads them on Eval
  mu::Parser parser;
};

Formula::Formula(const std::string& text, std::vector<std::string> variables)
    : text_(text), variables_(std::move(variables)), impl_(std::make_unique<Impl>()) {
  rejectNul(text_);
  impl_->values.assign(variables_.size(), 0.0);
  try {
    for (std::size_t i = 0; i < variables_.size(); ++i)
      impl_->parser.DefineVar(variables_[i], &impl_->values[i]);
    impl_->parser.SetExpr(text_);
    impl_->parser.Eval();  // muparser parses lazily: force the check now
  } catch (const mu::Parser::exception_type& e) {
    throw GeometryError(located(text_, e) + "; its variables are " + joined(variables_));
  }
}

Formula::Formula(const Formula& o) : Formula(o.text_, o.variables_) {}
Formula::~Formula() = default;

double Formula::operator()(const std::vector<double>& values) const {
  if (values.size() != variables_.size())
    throw GeometryError("formula '" + text_ + "': " + std::to_string(values.size()) +
                        " values for " + std::to_string(variables_.size()) + " variables");
  std::copy(values.begin(), values.end(), impl_->values.begin());  // muparser holds addresses
  double v = 0;
  try {
    v = impl_->parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    throw GeometryError(located(text_, e));
  }
  if (!std::isfinite(v)) {
    std::ostringstream at;
    at.precision(17);
    for (std::size_t i = 0; i < values.size(); ++i)
      at << (i ? ", " : "") << variables_[i] << " = " << values[i];
    throw GeometryError("formula '" + text_ + "' is not finite" +
                        (values.empty() ? std::string() : " for " + at.str()));
  }
  return v;
}

std::string Formula::syntaxProblem(const std::string& text) {
  try {
    rejectNul(text);
    std::deque<double> cells;
    mu::Parser parser;
    parser.SetVarFactory(anyVariable, &cells);
    parser.SetExpr(text);
    parser.Eval();
  } catch (const mu::Parser::exception_type& e) {
    return located(text, e);
  } catch (const GeometryError& e) {
    return e.what();
  }
  return "";
}

}  // namespace vaultgraph::geometry
