// Writing output files atomically: every file goes to a temporary name in the target
// directory first and is renamed into place only when all of them were written, so a failed
// run never leaves a partial or truncated file behind. Files are written one at a time
// (rendered, written, freed), so memory holds one file's bytes at most.
#pragma once

#include <filesystem>
#include <functional>
#include <ostream>
#include <string>
#include <utility>
#include <vector>

#include "vaultgraph/vaultgraph.hpp"

namespace vaultgraph::cli {

/// Files staged under temporary names in one directory; commit() renames them all into
/// place; destroying it without commit() removes them.
class StagedFiles {
 public:
  /// Creates `dir` when needed. Throws std::runtime_error naming it on failure.
  explicit StagedFiles(std::string dir);
  ~StagedFiles();
  StagedFiles(const StagedFiles&) = delete;
  StagedFiles& operator=(const StagedFiles&) = delete;

  /// Writes file `name` through `write` under a temporary name. Throws naming the file.
  void stage(const std::string& name, const std::function<void(std::ostream&)>& write);
  /// NAME.json and every export the value knows.
  void stageValue(const std::string& outputName, const Value& value);
  /// Renames every staged file into place. Throws naming the file on failure.
  void commit();

 private:
  std::string dir_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // tmp, final
  bool committed_ = false;
};

}  // namespace vaultgraph::cli
