// Streaming JSON writer (see json_writer.hpp).
#include "json_writer.hpp"

#include <string>

namespace vaultgraph::cli {

namespace {

bool isInline(const nlohmann::json& a) {
  if (a.size() > 8) return false;
  for (const auto& e : a)
    if (e.is_structured()) return false;
  return true;
}

void newline(std::ostream& out, int indent) {
  out << '\n';
  for (int k = 0; k < indent; ++k)
    out << ' ';
}

}  // namespace

void writeJson(std::ostream& out, const nlohmann::json& value, int indent) {
  if (value.is_object()) {
    if (value.empty()) {
      out << "{}";
      return;
    }
    out << '{';
    bool first = true;
    for (auto it = value.begin(); it != value.end(); ++it) {
      if (!first) out << ',';
      first = false;
      newline(out, indent + 2);
      out << nlohmann::json(it.key()).dump() << ": ";
      writeJson(out, it.value(), indent + 2);
    }
    newline(out, indent);
    out << '}';
  } else if (value.is_array()) {
    if (isInline(value)) {
      out << '[';
      for (std::size_t k = 0; k < value.size(); ++k)
        out << (k ? ", " : "") << value[k].dump();
      out << ']';
      return;
    }
    out << '[';
    for (std::size_t k = 0; k < value.size(); ++k) {
      if (k) out << ',';
      newline(out, indent + 2);
      writeJson(out, value[k], indent + 2);
    }
    newline(out, indent);
    out << ']';
  } else {
    out << value.dump();
  }
}

}  // namespace vaultgraph::cli
