// Reading the files a graph names (the graph file itself, Path params, the files nodes read):
// only regular files, at most kMaxInputFileBytes, and every refusal says why (errno text,
// "is a directory", "is not a regular file") instead of reading a directory, a FIFO or a
// device as if it were an empty or endless file.
#pragma once

#include <cstdint>
#include <stdexcept>
#include <string>

namespace vaultgraph {

/// The largest input file read (2 GiB): bigger files are refused before any byte is read.
inline constexpr std::uint64_t kMaxInputFileBytes = std::uint64_t(1) << 31;

/// Why `path` cannot be read as an input file ("does not exist", "is a directory", "is not a
/// regular file", "is larger than ...", or the system's reason), or "" when it can.
std::string inputFileProblem(const std::string& path);

/// Thrown by readInputFile; what() is "PATH: REASON".
class InputFileError : public std::runtime_error {
 public:
  InputFileError(const std::string& path, const std::string& reason)
      : std::runtime_error(path + ": " + reason), reason_(reason) {}
  const std::string& reason() const { return reason_; }

 private:
  std::string reason_;
};

/// The bytes of the regular file `path`. Throws InputFileError when inputFileProblem()
/// reports a problem or reading fails.
std::string readInputFile(const std::string& path);

}  // namespace vaultgraph
