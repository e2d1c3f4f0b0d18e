// Basic vocabulary of the geometry library: 2D points, per-element data, the error type.
// Conventions (docs/conventions.md): power distance d(x, p_i) = |x - p_i|^2 - w_i; z is up.
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <stdexcept>
#include <string>
#include <vector>

namespace vaultgraph::geometry {

using Point2 = Eigen::Vector2d;
using Point3 = Eigen::Vector3d;

/// Data attached to mesh elements, indexed by vertex / edge / face index.
template <class T>
using VertexData = std::vector<T>;
template <class T>
using EdgeData = std::vector<T>;
template <class T>
using FaceData = std::vector<T>;

/// A triangle as three vertex indices, counter-clockwise in xy.
using Face = std::array<int, 3>;
/// An undirected edge (i, j) with i < j.
using Edge = std::array<int, 2>;

/// Every failure of the library. The message names the offending vertex / edge / point index.
class GeometryError : public std::runtime_error {
 public:
  explicit GeometryError(const std::string& what) : std::runtime_error(what) {}
};

/// Deterministic uniform random numbers in [0, 1): std::mt19937_64 is specified bit-exactly
/// by the standard, std::uniform_real_distribution is not; we map the 64-bit output ourselves
/// (top 53 bits / 2^53) so results are identical with every standard library.
class Uniform01 {
 public:
  explicit Uniform01(std::uint64_t seed);
  ~Uniform01();
  Uniform01(const Uniform01&) = delete;
  Uniform01& operator=(const Uniform01&) = delete;
  double operator()();
  double operator()(double lo, double hi) { return lo + (hi - lo) * (*this)(); }

 private:
  struct Impl;
  Impl* impl_;
};

/// "(x, y)" with full precision, for error messages.
std::string format_point(const Point2& p);

}  // namespace vaultgraph::geometry
