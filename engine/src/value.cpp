// Content hashes and sizes of the built-in value types.
#include "vaultgraph/engine/value.hpp"

#include <cmath>
#include <sstream>

#include "vaultgraph/engine/json_source.hpp"

namespace vaultgraph {

std::string ValueExport::bytes() const {
  std::ostringstream out;
  write(out);
  return out.str();
}

std::optional<std::string> nonFiniteText(const std::string& name, double x) {
  if (std::isfinite(x)) return std::nullopt;
  return name + " = " + (std::isnan(x) ? "nan" : x > 0 ? "inf" : "-inf");
}

namespace {
std::optional<std::string> firstNonFiniteUnder(const nlohmann::json& v, const std::string& at) {
  if (v.is_number_float() && !std::isfinite(v.get<double>())) return at;
  if (v.is_array()) {
    for (std::size_t i = 0; i < v.size(); ++i)
      if (auto p = firstNonFiniteUnder(v[i], at + "/" + std::to_string(i))) return p;
  } else if (v.is_object()) {
    for (auto it = v.begin(); it != v.end(); ++it)
      if (auto p = firstNonFiniteUnder(it.value(), appendPointer(at, it.key()))) return p;
  }
  return std::nullopt;
}

Hash64 typedHash(std::string_view type, const void* data, std::size_t size) {
  return hashBytes(data, size, hashBytes(type.data(), type.size()));
}
}  // namespace

std::optional<std::string> firstNonFinitePointer(const nlohmann::json& v) {
  return firstNonFiniteUnder(v, "");
}

std::optional<std::string> Value::firstNonFinite() const {
  const nlohmann::json j = toJson();
  const std::optional<std::string> at = firstNonFinitePointer(j);
  if (!at) return std::nullopt;
  return nonFiniteText(at->empty() ? "value" : *at,
                       j.at(nlohmann::json::json_pointer(*at)).get<double>());
}

std::optional<std::string> NumberListValue::firstNonFinite() const {
  for (std::size_t i = 0; i < values.size(); ++i)
    if (auto bad = nonFiniteText("element " + std::to_string(i), values[i])) return bad;
  return std::nullopt;
}

std::optional<Hash64> NumberValue::contentHash() const {
  double v = value == 0.0 ? 0.0 : value;  // -0 and +0 are the same number
  return typedHash(kTypeName, &v, sizeof v);
}
std::optional<Hash64> IntegerValue::contentHash() const {
  return typedHash(kTypeName, &value, sizeof value);
}
std::optional<Hash64> StringValue::contentHash() const {
  return typedHash(kTypeName, value.data(), value.size());
}
std::optional<Hash64> NumberListValue::contentHash() const {
  return typedHash(kTypeName, values.data(), values.size() * sizeof(double));
}
std::optional<Hash64> BoolValue::contentHash() const {
  const char b = value ? 1 : 0;
  return typedHash(kTypeName, &b, 1);
}
std::optional<Hash64> PointValue::contentHash() const {
  double xy[2] = {x == 0.0 ? 0.0 : x, y == 0.0 ? 0.0 : y};  // -0 and +0 are the same
  return typedHash(kTypeName, xy, sizeof xy);
}
std::size_t RecordValue::approxBytes() const {
  return sizeof(*this) + value.dump().size();
}
std::optional<Hash64> RecordValue::contentHash() const {
  std::string text = value.dump();  // object keys are sorted: canonical
  return typedHash(kTypeName, text.data(), text.size());
}

}  // namespace vaultgraph
