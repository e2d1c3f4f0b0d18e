// Fuzz harness: a CSV file of points (the PointSet node's `file` and `domain_file`). The
// reader takes a path, so each input is written to an in-memory file (memfd) first.
#include <sys/mman.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <exception>
#include <string>

#include "fuzz_input.hpp"
#include "node_params.hpp"

namespace {

// One anonymous in-memory file for the whole run, rewritten for every input.
const std::string& inputPath(const std::string& text) {
  static const int fd = memfd_create("vaultgraph-fuzz.csv", 0);
  static const std::string path = "/proc/self/fd/" + std::to_string(fd);
  if (fd < 0 || ftruncate(fd, 0) != 0 ||
      pwrite(fd, text.data(), text.size(), 0) != static_cast<ssize_t>(text.size()))
    std::terminate();
  return path;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const auto text = vaultgraph::fuzz::fuzzInput(data, size);
  if (!text) return 0;
  const std::string& path = inputPath(*text);
  try {
    (void)vaultgraph::nodes::readPointsCsv(path);
  } catch (const std::exception&) {
    // a node turns any exception into an error naming the node: that is the contract
  }
  return 0;
}
