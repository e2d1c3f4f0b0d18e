// Packing a value's arrays into one binary message (see array_message.hpp).
#include "array_message.hpp"

#include "array_digest.hpp"

#include <algorithm>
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

/// The rows of `a` (its first dimension) whose bytes are not all zero, when sending only
/// those (their indices, then the rows) takes less than half the array's bytes; nothing
/// otherwise (and for arrays without rows).
std::optional<std::vector<std::int32_t>> sparseRows(const ValueArray& a, std::size_t bytes) {
  if (a.shape.empty() || a.shape[0] == 0 || bytes == 0) return std::nullopt;
  const std::size_t rowBytes = bytes / a.shape[0];
  const auto* p = static_cast<const unsigned char*>(a.data);
  std::vector<std::int32_t> rows;
  for (std::size_t row = 0; row < a.shape[0]; ++row) {
    const unsigned char* r = p + row * rowBytes;
    if (std::any_of(r, r + rowBytes, [](unsigned char c) { return c != 0; }))
      rows.push_back(std::int32_t(row));
    if (roundUp8(4 * rows.size()) + rows.size() * rowBytes >= bytes / 2) return std::nullopt;
  }
  return rows;
}

}  // namespace

std::string arrayMessage(nlohmann::json reply, const ArrayValue& arrays,
                         const std::vector<std::string>& only,
                         const std::map<std::string, std::string>& known,
                         const std::map<std::string, std::string>& knownXy, bool sparse) {
  const std::vector<ValueArray> list = selected(arrays.arrays(), only);
  reply["value"] = arrays.nonArrayJson();
  // offsets depend on the header's length, which depends on the offsets' digits: lay the
  // arrays out relative to the data start, then fix the data start once the header is known
  std::vector<std::size_t> sizes, relative;
  std::vector<std::string> digests, xyDigests;
  std::vector<bool> unchanged, zOnly;
  std::vector<std::optional<std::vector<std::int32_t>>> rowsSent;  // of a sparse array
  std::vector<std::size_t> rowBytes;
  std::size_t total = 0;
  for (const ValueArray& a : list) {
    std::size_t count = 1;
    for (std::size_t s : a.shape)
      count *= s;
    const std::size_t bytes = count * elementBytes(a.element);
    digests.push_back(arrayDigest(a, bytes));
    xyDigests.push_back(isPoints3(a) ? xyDigest(a) : "");
    const auto k = known.find(a.name);
    unchanged.push_back(k != known.end() && k->second == digests.back());
    const auto kxy = knownXy.find(a.name);
    zOnly.push_back(!unchanged.back() && isPoints3(a) && kxy != knownXy.end() &&
                    kxy->second == xyDigests.back());
    rowsSent.push_back(sparse && !unchanged.back() && !zOnly.back() ? sparseRows(a, bytes)
                                                                    : std::nullopt);
    rowBytes.push_back(a.shape.empty() || a.shape[0] == 0 ? 0 : bytes / a.shape[0]);
    const std::size_t rowCount = rowsSent.back() ? rowsSent.back()->size() : 0;
    sizes.push_back(unchanged.back()  ? 0
                    : zOnly.back()    ? a.shape[0] * 8
                    : rowsSent.back() ? roundUp8(4 * rowCount) + rowCount * rowBytes.back()
                                      : bytes);
    relative.push_back(total);
    total += roundUp8(sizes.back());
  }
  std::size_t dataStart = 0;
  std::string header;
  for (;;) {
    nlohmann::json described = nlohmann::json::array();
    for (std::size_t i = 0; i < list.size(); ++i) {
      nlohmann::json entry = {{"name", list[i].name},
                              {"element", elementName(list[i].element)},
                              {"shape", list[i].shape},
                              {"digest", digests[i]}};
      if (!xyDigests[i].empty()) entry["xy_digest"] = xyDigests[i];
      if (unchanged[i]) {
        entry["unchanged"] = true;
      } else {
        if (zOnly[i]) entry["z_only"] = true;
        if (rowsSent[i]) entry["sparse_rows"] = rowsSent[i]->size();
        entry["offset"] = dataStart + relative[i];
        entry["bytes"] = sizes[i];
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
  for (std::size_t i = 0; i < list.size(); ++i) {
    char* to = message.data() + dataStart + relative[i];
    if (zOnly[i]) {  // the z column of [n, 3] doubles
      const auto* from = static_cast<const double*>(list[i].data);
      for (std::size_t row = 0; row < list[i].shape[0]; ++row)
        std::memcpy(to + 8 * row, from + 3 * row + 2, 8);
    } else if (rowsSent[i]) {  // the row indices (int32, zero-padded to 8), then the rows
      const std::vector<std::int32_t>& rows = *rowsSent[i];
      if (!rows.empty())
        std::memcpy(to, rows.data(), 4 * rows.size());  // (an all-zero array: none)
      char* rowsTo = to + roundUp8(4 * rows.size());
      const auto* from = static_cast<const char*>(list[i].data);
      for (std::size_t k = 0; k < rows.size(); ++k)
        std::memcpy(rowsTo + k * rowBytes[i], from + std::size_t(rows[k]) * rowBytes[i],
                    rowBytes[i]);
    } else if (sizes[i] > 0) {
      std::memcpy(to, list[i].data, sizes[i]);
    }
  }
  return message;
}

}  // namespace vaultgraph::server
