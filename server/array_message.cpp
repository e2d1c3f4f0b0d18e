// Packing a value's arrays into one binary message (see array_message.hpp).
#include "array_message.hpp"

#include "array_digest.hpp"

#include <algorithm>
#include <chrono>
#include <cstdint>
#include <cstring>
#include <optional>
#include <stdexcept>
#include <vector>

namespace vaultgraph::server {

namespace {

std::size_t elementBytes(ValueArray::Element e) {
  switch (e) {
    case ValueArray::Element::float64:
      return 8;
    case ValueArray::Element::int32:
      return 4;
    case ValueArray::Element::boolean:
      return 1;
  }
  return 1;
}

const char* elementName(ValueArray::Element e) {
  switch (e) {
    case ValueArray::Element::float64:
      return "float64";
    case ValueArray::Element::int32:
      return "int32";
    case ValueArray::Element::boolean:
      return "uint8";
  }
  return "uint8";
}

std::size_t roundUp8(std::size_t n) {
  return (n + 7) / 8 * 8;
}

/// The arrays of `all` that `only` names (all of them when `only` is empty).
std::vector<ValueArray> selected(std::vector<ValueArray> all,
                                 const std::vector<std::string>& only) {
  if (only.empty()) return all;
  for (const std::string& name : only)
    if (std::none_of(all.begin(), all.end(), [&](const ValueArray& a) { return a.name == name; })) {
      std::string known;
      for (const ValueArray& a : all)
        known += (known.empty() ? "" : ", ") + a.name;
      throw std::invalid_argument("no array '" + name + "' in this value (it has " + known + ")");
    }
  std::vector<ValueArray> kept;
  for (ValueArray& a : all)
    if (std::find(only.begin(), only.end(), a.name) != only.end()) kept.push_back(std::move(a));
  return kept;
}

/// The rows (first dimension) of an array of `shape` whose bytes are not all zero, when sending
/// only those (their indices, then the rows) takes less than half the array's bytes; nothing
/// otherwise (and for arrays without rows).
std::optional<std::vector<std::int32_t>> sparseRows(const std::vector<std::size_t>& shape,
                                                    const void* data, std::size_t bytes) {
  if (shape.empty() || shape[0] == 0 || bytes == 0) return std::nullopt;
  const std::size_t rowBytes = bytes / shape[0];
  const auto* p = static_cast<const unsigned char*>(data);
  std::vector<std::int32_t> rows;
  for (std::size_t row = 0; row < shape[0]; ++row) {
    const unsigned char* r = p + row * rowBytes;
    if (std::any_of(r, r + rowBytes, [](unsigned char c) { return c != 0; }))
      rows.push_back(std::int32_t(row));
    if (roundUp8(4 * rows.size()) + rows.size() * rowBytes >= bytes / 2) return std::nullopt;
  }
  return rows;
}

/// How one array goes: its bytes as sent (the value's, or float32 copies of its doubles),
/// and which of the reduced forms (array_message.hpp).
struct ArrayPlan {
  const ValueArray* array = nullptr;
  const void* data = nullptr;     ///< the elements as sent: array->data or `narrowed`
  std::vector<float> narrowed;    ///< float32 copies of a float64 array's elements
  std::size_t elementBytes = 0;   ///< as sent
  const char* element = nullptr;  ///< as sent: "float64", "float32", "int32", "uint8"
  std::size_t bytes = 0;          ///< of all elements as sent
  std::size_t rowBytes = 0;       ///< of one row (first dimension) as sent
  std::string digest, xyDigest;   ///< of the value's own elements (doubles stay doubles)
  bool unchanged = false, zOnly = false;
  std::optional<std::vector<std::int32_t>> rowsSent;  ///< of a sparse array
  std::size_t size = 0;                               ///< bytes in the message
  std::size_t relative = 0;                           ///< offset from the data start
};

ArrayPlan planOf(const ValueArray& a, bool narrow, const std::map<std::string, std::string>& known,
                 const std::map<std::string, std::string>& knownXy, bool sparse) {
  ArrayPlan plan;
  plan.array = &a;
  std::size_t count = 1;
  for (std::size_t s : a.shape)
    count *= s;
  plan.digest = arrayDigest(a, count * elementBytes(a.element));
  plan.xyDigest = isPoints3(a) ? xyDigest(a) : "";
  if (narrow) {
    const auto* from = static_cast<const double*>(a.data);
    plan.narrowed.assign(from, from + count);  // round to nearest (IEEE 754)
    plan.data = plan.narrowed.data();
    plan.elementBytes = 4;
    plan.element = "float32";
  } else {
    plan.data = a.data;
    plan.elementBytes = elementBytes(a.element);
    plan.element = elementName(a.element);
  }
  plan.bytes = count * plan.elementBytes;
  plan.rowBytes = a.shape.empty() || a.shape[0] == 0 ? 0 : plan.bytes / a.shape[0];
  const auto k = known.find(a.name);
  plan.unchanged = k != known.end() && k->second == plan.digest;
  const auto kxy = knownXy.find(a.name);
  plan.zOnly =
      !plan.unchanged && isPoints3(a) && kxy != knownXy.end() && kxy->second == plan.xyDigest;
  if (sparse && !plan.unchanged) plan.rowsSent = sparseRows(a.shape, plan.data, plan.bytes);
  const std::size_t rowCount = plan.rowsSent ? plan.rowsSent->size() : 0;
  // both possible (reaction vectors after a load change: their x, y stay): the smaller one
  if (plan.zOnly && plan.rowsSent) {
    if (roundUp8(4 * rowCount) + rowCount * plan.rowBytes < a.shape[0] * plan.elementBytes)
      plan.zOnly = false;
    else
      plan.rowsSent.reset();
  }
  plan.size = plan.unchanged  ? 0
              : plan.zOnly    ? a.shape[0] * plan.elementBytes
              : plan.rowsSent ? roundUp8(4 * rowCount) + rowCount * plan.rowBytes
                              : plan.bytes;
  return plan;
}

/// Writes the bytes of `plan` to `to` (plan.size of them).
void writeArray(const ArrayPlan& plan, char* to) {
  const auto* from = static_cast<const char*>(plan.data);
  const std::size_t e = plan.elementBytes;
  if (plan.zOnly) {  // the z column of [n, 3] points
    for (std::size_t row = 0; row < plan.array->shape[0]; ++row)
      std::memcpy(to + e * row, from + e * (3 * row + 2), e);
  } else if (plan.rowsSent) {  // the row indices (int32, zero-padded to 8), then the rows
    const std::vector<std::int32_t>& rows = *plan.rowsSent;
    if (!rows.empty()) std::memcpy(to, rows.data(), 4 * rows.size());  // (an all-zero array: none)
    char* rowsTo = to + roundUp8(4 * rows.size());
    for (std::size_t k = 0; k < rows.size(); ++k)
      std::memcpy(rowsTo + k * plan.rowBytes, from + std::size_t(rows[k]) * plan.rowBytes,
                  plan.rowBytes);
  } else if (plan.size > 0) {
    std::memcpy(to, from, plan.size);
  }
}

}  // namespace

std::string arrayMessage(nlohmann::json reply, const ArrayValue& arrays,
                         const std::vector<std::string>& only,
                         const std::map<std::string, std::string>& known,
                         const std::map<std::string, std::string>& knownXy, bool sparse,
                         const std::vector<std::string>& asFloat32) {
  const auto began = std::chrono::steady_clock::now();
  const std::vector<ValueArray> list = selected(arrays.arrays(), only);
  for (const std::string& name : asFloat32) {
    const auto a =
        std::find_if(list.begin(), list.end(), [&](const ValueArray& x) { return x.name == name; });
    if (a == list.end())
      throw std::invalid_argument("\"float32\" names '" + name + "', which is not sent");
    if (a->element != ValueArray::Element::float64)
      throw std::invalid_argument("\"float32\" names '" + name + "', an array of " +
                                  elementName(a->element) + ", not float64");
  }
  reply["value"] = arrays.nonArrayJson();
  // offsets depend on the header's length, which depends on the offsets' digits: lay the
  // arrays out relative to the data start, then fix the data start once the header is known
  std::vector<ArrayPlan> plans;
  plans.reserve(list.size());
  std::size_t total = 0;
  for (const ValueArray& a : list) {
    const bool narrow = std::find(asFloat32.begin(), asFloat32.end(), a.name) != asFloat32.end();
    plans.push_back(planOf(a, narrow, known, knownXy, sparse));
    plans.back().relative = total;
    total += roundUp8(plans.back().size);
  }
  // the time taken so far (the arrays' digests, float32 copies and sparse rows, the value's
  // other members), for a reply that carries the server's times
  if (reply.contains("timing") && reply["timing"].is_object())
    reply["timing"]["pack_ms"] =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - began).count();
  std::size_t dataStart = 0;
  std::string header;
  for (;;) {
    nlohmann::json described = nlohmann::json::array();
    for (const ArrayPlan& p : plans) {
      nlohmann::json entry = {{"name", p.array->name},
                              {"element", p.element},
                              {"shape", p.array->shape},
                              {"digest", p.digest}};
      if (!p.xyDigest.empty()) entry["xy_digest"] = p.xyDigest;
      if (p.unchanged) {
        entry["unchanged"] = true;
      } else {
        if (p.zOnly) entry["z_only"] = true;
        if (p.rowsSent) entry["sparse_rows"] = p.rowsSent->size();
        entry["offset"] = dataStart + p.relative;
        entry["bytes"] = p.size;
      }
      described.push_back(std::move(entry));
    }
    reply["arrays"] = described;
    reply["message_bytes"] = dataStart + total;
    header = reply.dump(-1, ' ', false, nlohmann::json::error_handler_t::replace);
    if (4 + header.size() <= dataStart) break;    // fits (the gap is padded)
    dataStart = roundUp8(4 + header.size()) + 8;  // room for a few more digits
  }
  std::string message(dataStart + total, '\0');
  const std::uint32_t headerLength = std::uint32_t(header.size());
  std::memcpy(message.data(), &headerLength, 4);
  std::memcpy(message.data() + 4, header.data(), header.size());
  // pad the header with spaces (still valid JSON after it is cut at H) up to the data start
  for (std::size_t i = 4 + header.size(); i < dataStart; ++i)
    message[i] = ' ';
  for (const ArrayPlan& p : plans)
    writeArray(p, message.data() + dataStart + p.relative);
  return message;
}

}  // namespace vaultgraph::server
