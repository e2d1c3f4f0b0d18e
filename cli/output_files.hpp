// Writing output files atomically: every file goes to a temporary name in the target
// directory first and is renamed into place only when all of them were written, so a failed
// run never leaves a partial or truncated file behind.
#pragma once

#include <string>
#include <utility>
#include <vector>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

struct OutputFile {
  std::string name;  ///< file name inside the directory, e.g. "vault.json"
  std::string bytes;
};

/// The files of one output value: NAME.json plus every export the value knows.
std::vector<OutputFile> filesForValue(const std::string& outputName, const Value& value);

/// Creates `dir` when needed and writes all files, atomically as above.
/// Throws std::runtime_error naming the file on failure; then nothing was renamed into place.
void writeFilesAtomically(const std::string& dir, const std::vector<OutputFile>& files);

}  // namespace vaultgraph::cli
