// JSON text layout (see json_text.hpp).
#include "vaultgraph/engine/json_text.hpp"

#include <charconv>
#include <cmath>
#include <string>

namespace vaultgraph {

namespace {

bool isInline(const nlohmann::json& a) {
  if (a.size() > 8) return false;
  for (const auto& e : a)
    if (e.is_structured()) return false;
  return true;
}

void lineBreak(std::ostream& out, int indent) {
  out << '\n';
  for (int k = 0; k < indent; ++k)
    out << ' ';
}

}  // namespace

void appendJsonNumber(std::string& text, double x) {
  if (!std::isfinite(x)) {
    text += "null";
    return;
  }
  char buf[64];
  // the digit generation nlohmann-json's dump() uses, so streamed files match dumped ones
  const char* end = nlohmann::detail::to_chars(buf, buf + sizeof buf, x);
  text.append(buf, std::size_t(end - buf));
}

void appendJsonNumber(std::string& text, long long x) {
  char buf[24];
  const auto r = std::to_chars(buf, buf + sizeof buf, x);
  text.append(buf, std::size_t(r.ptr - buf));
}

void writeJson(std::ostream& out, const nlohmann::json& value, int indent) {
  if (value.is_object()) {
    JsonObjectStream object(out, indent);
    for (auto it = value.begin(); it != value.end(); ++it)
      object.member(it.key(), it.value());
    object.finish();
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
      lineBreak(out, indent + 2);
      writeJson(out, value[k], indent + 2);
    }
    lineBreak(out, indent);
    out << ']';
  } else {
    out << value.dump();
  }
}

void JsonObjectStream::beginMember(std::string_view key) {
  out_ << (empty_ ? "{" : ",");
  empty_ = false;
  newline(indent_ + 2);
  out_ << nlohmann::json(key).dump() << ": ";
}

void JsonObjectStream::member(std::string_view key, const nlohmann::json& value) {
  beginMember(key);
  writeJson(out_, value, indent_ + 2);
}

void JsonObjectStream::newline(int indent) {
  lineBreak(out_, indent);
}

void JsonObjectStream::finish() {
  if (empty_) {
    out_ << "{}";
    return;
  }
  newline(indent_);
  out_ << '}';
}

}  // namespace vaultgraph
