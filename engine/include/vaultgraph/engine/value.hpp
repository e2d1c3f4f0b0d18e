// Values: what flows along the links of a graph.
//
// A value is immutable and shared (`ValuePtr = shared_ptr<const Value>`): a cached output
// handed to three consumers is one object, never copied. Every value type has a name (used
// in port declarations and messages), reports its approximate size (for the cache's byte
// budget), hashes its content (for early cut-off: a recomputed output that hashes equal to
// the previous one leaves its consumers cached) and converts itself to JSON (for `run --out`,
// the session protocol and embedding hosts). nodes/ adds domain types by subclassing Value;
// engine/ never needs to know them.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>
#include <memory>
#include <nlohmann/json.hpp>
#include <optional>
#include <ostream>
#include <string>
#include <string_view>
#include <vector>

#include "vaultgraph/engine/hash.hpp"

namespace vaultgraph {

/// A file rendering of a value beyond its JSON form, e.g. {"obj", writes "v 0 0 0\n..."}.
/// Rendered on demand: a host asking for one format pays only for that one, and a writer
/// streams each file to disk before rendering the next (a 10^6-vertex SVG is ~0.5 GB).
struct ValueExport {
  std::string extension;                     ///< without the dot
  std::function<void(std::ostream&)> write;  ///< renders the file; valid while the value lives
  std::string bytes() const;                 ///< the rendering as a string
};

class Value {
 public:
  virtual ~Value() = default;
  /// The type's name as used in port declarations ("Number", "Triangulation").
  virtual std::string_view typeName() const = 0;
  /// Approximate memory held by this value, in bytes (for the cache budget).
  virtual std::size_t approxBytes() const = 0;
  /// Hash of the content: equal content must hash equal. Return nullopt when hashing is not
  /// worth it; the engine then treats every recomputation as a change (no early cut-off).
  virtual std::optional<Hash64> contentHash() const = 0;
  /// The value as JSON; must be deterministic (same value, same bytes).
  virtual nlohmann::json toJson() const = 0;
  /// Further file formats this value knows (OBJ, PLY, SVG ...). Default: none.
  virtual std::vector<ValueExport> exports() const { return {}; }
  /// The first non-finite number of the value, named ("axial_forces[12] = inf"), or nullopt
  /// when every number is finite. The engine asks every output after its node computed and
  /// fails the node otherwise, so no output is ever non-finite. Default: searches toJson()
  /// (override it for large values).
  virtual std::optional<std::string> firstNonFinite() const;
};

/// "NAME = inf" / "NAME = -inf" / "NAME = nan" when x is not finite, else nullopt.
std::optional<std::string> nonFiniteText(const std::string& name, double x);
/// The JSON Pointer (relative to `v`; "" is `v` itself) of the first non-finite number
/// inside `v`, or nullopt.
std::optional<std::string> firstNonFinitePointer(const nlohmann::json& v);

using ValuePtr = std::shared_ptr<const Value>;

/// Port type that accepts any value type (inputs only).
inline constexpr std::string_view kAnyType = "Any";

// ---- Built-in scalar and record types ---------------------------------------------------

/// A double. Type name "Number".
struct NumberValue final : Value {
  explicit NumberValue(double v) : value(v) {}
  double value;
  static constexpr std::string_view kTypeName = "Number";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this); }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return value; }
  std::optional<std::string> firstNonFinite() const override {
    return nonFiniteText("value", value);
  }
};

/// A 64-bit integer. Type name "Integer".
struct IntegerValue final : Value {
  explicit IntegerValue(std::int64_t v) : value(v) {}
  std::int64_t value;
  static constexpr std::string_view kTypeName = "Integer";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this); }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return value; }
};

/// A string. Type name "String".
struct StringValue final : Value {
  explicit StringValue(std::string v) : value(std::move(v)) {}
  std::string value;
  static constexpr std::string_view kTypeName = "String";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this) + value.capacity(); }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return value; }
};

/// A list of doubles. Type name "NumberList".
struct NumberListValue final : Value {
  explicit NumberListValue(std::vector<double> v) : values(std::move(v)) {}
  std::vector<double> values;
  static constexpr std::string_view kTypeName = "NumberList";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override {
    return sizeof(*this) + values.capacity() * sizeof(double);
  }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return values; }
  std::optional<std::string> firstNonFinite() const override;
};

/// A bool. Type name "Bool".
struct BoolValue final : Value {
  explicit BoolValue(bool v) : value(v) {}
  bool value;
  static constexpr std::string_view kTypeName = "Bool";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this); }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return value; }
};

/// A point of the plane, as JSON [x, y]. Type name "Point".
struct PointValue final : Value {
  PointValue(double px, double py) : x(px), y(py) {}
  double x, y;
  static constexpr std::string_view kTypeName = "Point";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override { return sizeof(*this); }
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return {x, y}; }
};

/// A JSON record (reports, logs, metrics). Type name "Record".
struct RecordValue final : Value {
  explicit RecordValue(nlohmann::json v) : value(std::move(v)) {}
  nlohmann::json value;
  static constexpr std::string_view kTypeName = "Record";
  std::string_view typeName() const override { return kTypeName; }
  std::size_t approxBytes() const override;
  std::optional<Hash64> contentHash() const override;
  nlohmann::json toJson() const override { return value; }
};

template <class T, class... Args>
ValuePtr makeValue(Args&&... args) {
  return std::make_shared<const T>(std::forward<Args>(args)...);
}

}  // namespace vaultgraph
