// Reading input files safely (see input_file.hpp).
#include "vaultgraph/engine/input_file.hpp"

#include <sys/stat.h>

#include <cerrno>
#include <cstring>
#include <fstream>

namespace vaultgraph {

namespace {
std::string problemOf(const struct stat& st) {
  if (S_ISDIR(st.st_mode)) return "is a directory";
  if (!S_ISREG(st.st_mode)) return "is not a regular file";
  if (std::uint64_t(st.st_size) > kMaxInputFileBytes)
    return "is larger than the input file limit of " + std::to_string(kMaxInputFileBytes >> 20) +
           " MiB (" + std::to_string(st.st_size) + " bytes)";
  return "";
}
}  // namespace

std::string inputFileProblem(const std::string& path) {
  struct stat st {};
  if (::stat(path.c_str(), &st) != 0)
    return errno == ENOENT ? "does not exist"
                           : std::string("cannot be read: ") + std::strerror(errno);
  return problemOf(st);
}

std::string readInputFile(const std::string& path) {
  // Opened first and checked through the open descriptor's path would still race; a FIFO is
  // refused before open() so that opening it cannot block.
  if (std::string why = inputFileProblem(path); !why.empty()) throw InputFileError(path, why);
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputFileError(path, std::string("cannot be read: ") + std::strerror(errno));
  std::string bytes;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  in.seekg(0, std::ios::beg);
  if (size > 0) bytes.resize(std::size_t(size));
  in.read(bytes.data(), std::streamsize(bytes.size()));
  if (in.gcount() != std::streamsize(bytes.size()))
    throw InputFileError(path, "cannot be read: the file changed while it was read");
  return bytes;
}

}  // namespace vaultgraph
