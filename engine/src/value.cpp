// Content hashes and sizes of the built-in value types.
#include "vaultgraph/engine/value.hpp"

#include <sstream>

namespace vaultgraph {

std::string ValueExport::bytes() const {
  std::ostringstream out;
  write(out);
  return out.str();
}

namespace {
Hash64 typedHash(std::string_view type, const void* data, std::size_t size) {
  return hashBytes(data, size, hashBytes(type.data(), type.size()));
}
}  // namespace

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
std::size_t RecordValue::approxBytes() const {
  return sizeof(*this) + value.dump().size();
}
std::optional<Hash64> RecordValue::contentHash() const {
  std::string text = value.dump();  // object keys are sorted: canonical
  return typedHash(kTypeName, text.data(), text.size());
}

}  // namespace vaultgraph
