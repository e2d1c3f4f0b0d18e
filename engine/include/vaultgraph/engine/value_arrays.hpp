// Typed arrays a value lets hosts read in place: a name, an element type, a shape and a
// pointer into the value (or into a small buffer made for it, for packed bools). Python's
// `Graph.get()` wraps them as read-only numpy arrays that keep the value alive, so a
// 10^5-vertex network reaches Python without converting 10^6 numbers through JSON.
// A value type offers them by also deriving from ArrayValue (nodes/values.hpp).
#pragma once

#include <cstddef>
#include <cstdint>
#include <memory>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace vaultgraph {

struct ValueArray {
  enum class Element { float64, int32, boolean };
  std::string name;  ///< the key it has in the value's JSON form
  Element element = Element::float64;
  std::vector<std::size_t> shape;     ///< {n}, {n, k} or {n, k, l}, row-major, contiguous
  const void* data = nullptr;         ///< valid while the value (and `owned`) lives
  std::shared_ptr<const void> owned;  ///< set when the array is a copy made for the host
};

/// A value whose big members are arrays: arrays() plus the rest as JSON give its toJson().
class ArrayValue {
 public:
  virtual ~ArrayValue() = default;
  virtual std::vector<ValueArray> arrays() const = 0;
  /// The members that are not arrays() (toJson() without those keys).
  virtual nlohmann::json nonArrayJson() const = 0;
};

}  // namespace vaultgraph
