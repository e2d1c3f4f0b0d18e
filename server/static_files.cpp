// Request target -> file under the root (see static_files.hpp).
#include "static_files.hpp"

#include <filesystem>
#include <map>

namespace vaultgraph::server {

namespace fs = std::filesystem;

namespace {

int hexDigit(char c) {
  if (c >= '0' && c <= '9') return c - '0';
  if (c >= 'a' && c <= 'f') return c - 'a' + 10;
  if (c >= 'A' && c <= 'F') return c - 'A' + 10;
  return -1;
}

/// Percent-decodes a path; nullopt when an escape is malformed or decodes to NUL.
std::optional<std::string> percentDecode(const std::string& s) {
  std::string out;
  for (std::size_t i = 0; i < s.size(); ++i) {
    if (s[i] != '%') {
      out += s[i];
      continue;
    }
    if (i + 2 >= s.size()) return std::nullopt;
    const int hi = hexDigit(s[i + 1]), lo = hexDigit(s[i + 2]);
    if (hi < 0 || lo < 0 || (hi == 0 && lo == 0)) return std::nullopt;
    out += char(hi * 16 + lo);
    i += 2;
  }
  return out;
}

}  // namespace

std::string contentTypeOf(const std::string& fileName) {
  static const std::map<std::string, std::string> types = {
      {".html", "text/html; charset=utf-8"},
      {".js", "text/javascript; charset=utf-8"},
      {".mjs", "text/javascript; charset=utf-8"},
      {".css", "text/css; charset=utf-8"},
      {".json", "application/json"},
      {".svg", "image/svg+xml"},
      {".png", "image/png"},
      {".wasm", "application/wasm"},
      {".ico", "image/x-icon"}};
  const std::string ext = fs::path(fileName).extension().string();
  auto it = types.find(ext);
  return it == types.end() ? "application/octet-stream" : it->second;
}

std::optional<StaticFile> resolveStaticFile(const std::string& root, const std::string& target) {
  std::string path = target.substr(0, target.find_first_of("?#"));
  if (path.empty() || path[0] != '/') return std::nullopt;
  std::optional<std::string> decoded = percentDecode(path);
  if (!decoded || decoded->find('\\') != std::string::npos) return std::nullopt;
  // every segment must be a plain name: no "..", no ".", no empty segment after the first
  std::string relative = decoded->substr(1);
  if (relative.empty()) relative = "index.html";
  std::size_t start = 0;
  while (start <= relative.size()) {
    std::size_t slash = relative.find('/', start);
    if (slash == std::string::npos) slash = relative.size();
    const std::string segment = relative.substr(start, slash - start);
    if (segment.empty() || segment == "." || segment == "..") return std::nullopt;
    start = slash + 1;
  }
  std::error_code ec;
  const fs::path base = fs::canonical(root, ec);
  if (ec) return std::nullopt;
  const fs::path file = fs::canonical(base / relative, ec);  // resolves symlinks
  if (ec || !fs::is_regular_file(file, ec)) return std::nullopt;
  // the resolved file must still lie under the root (a symlink may point elsewhere)
  const std::string baseText = base.string() + "/";
  if (file.string().compare(0, baseText.size(), baseText) != 0) return std::nullopt;
  return StaticFile{file.string(), contentTypeOf(file.string())};
}

}  // namespace vaultgraph::server
