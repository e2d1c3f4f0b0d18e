// The static files of the studio page: maps a request target ("/app.js?v=1") to a file
// under one root folder, and never to anything outside it (no "..", no symlink escapes, no
// absolute or encoded paths), with the Content-Type of its extension.
#pragma once

#include <optional>
#include <string>

namespace vaultgraph::server {

struct StaticFile {
  std::string path;         ///< the file on disk, inside the root
  std::string contentType;  ///< e.g. "text/javascript"
};

/// The file `target` names under `root`, or nullopt when it names none (missing, a
/// directory, outside the root, or a malformed target). "/" is "/index.html".
std::optional<StaticFile> resolveStaticFile(const std::string& root, const std::string& target);

/// The Content-Type for a file name by its extension ("application/octet-stream" if unknown).
std::string contentTypeOf(const std::string& fileName);

}  // namespace vaultgraph::server
