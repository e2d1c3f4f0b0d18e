// Deterministic RNG and small formatting helpers (see types.hpp).
#include "geometry/core/types.hpp"

#include <random>

#include <sstream>
#include "geometry/core/number_text.hpp"

namespace vaultgraph::geometry {

struct Uniform01::Impl {
  std::mt19937_64 engine;
};

Uniform01::Uniform01(std::uint64_t seed) : impl_(new Impl{std::mt19937_64(seed)}) {}
Uniform01::~Uniform01() {
  delete impl_;
}

double Uniform01::operator()() {
  // top 53 bits -> [0, 1) exactly representable, no rounding up to 1.
  return static_cast<double>(impl_->engine() >> 11) * (1.0 / 9007199254740992.0);
}

std::string format_point(const Point2& p) {
  std::ostringstream s;
  s << "(" << Shortest{p.x()} << ", " << Shortest{p.y()} << ")";  // reads back exactly
  return s.str();
}

}  // namespace vaultgraph::geometry
