// The first non-finite number of a domain value, field by field, for the values'
// Value::firstNonFinite overrides: the engine fails a node whose output has one.
#pragma once

#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "geometry/core/types.hpp"
#include "vaultgraph/engine/value.hpp"

namespace vaultgraph::nodes {

/// Scans fields in order and keeps the first non-finite number, named "field[i]" (with
/// ".x" / ".y" / ".z" for points): scan.add("loads", F).add("vertices", V).result().
class NonFiniteScan {
 public:
  NonFiniteScan& add(const std::string& name, double x) {
    if (!found_) found_ = nonFiniteText(name, x);
    return *this;
  }
  NonFiniteScan& add(const std::string& name, const std::vector<double>& v) {
    for (std::size_t i = 0; i < v.size() && !found_; ++i)
      if (!std::isfinite(v[i])) add(name + "[" + std::to_string(i) + "]", v[i]);
    return *this;
  }
  NonFiniteScan& add(const std::string& name, const std::vector<geometry::Point2>& v) {
    return addPoints(name, v);
  }
  NonFiniteScan& add(const std::string& name, const std::vector<geometry::Point3>& v) {
    return addPoints(name, v);
  }
  const std::optional<std::string>& result() const { return found_; }

 private:
  template <class Points>
  NonFiniteScan& addPoints(const std::string& name, const Points& v) {
    static const char* kAxes[] = {".x", ".y", ".z"};
    for (std::size_t i = 0; i < v.size() && !found_; ++i)
      for (int k = 0; k < int(v[i].size()) && !found_; ++k)
        if (!std::isfinite(v[i][k])) add(name + "[" + std::to_string(i) + "]" + kAxes[k], v[i][k]);
    return *this;
  }
  std::optional<std::string> found_;
};

}  // namespace vaultgraph::nodes
