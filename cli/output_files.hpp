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
  /// NAME.json (when "json" is chosen) and NAME.EXT for each chosen export the value knows
  /// (format names: output_formats.hpp). A "json" export streams NAME.json in place of the
  /// generic toJson() text (same bytes, no document in memory). Returns the chosen formats
  /// the value does not know.
  std::vector<std::string> stageValue(const std::string& outputName, const Value& value,
                                      const std::vector<std::string>& formats);
  /// Renames every staged file into place, all or nothing: checks every target first, and
  /// when a rename fails puts back what was renamed before it (and the files it replaced).
  /// Throws naming the file on failure.
  void commit();
  std::size_t fileCount() const { return staged_.size(); }
  std::size_t bytes() const { return bytes_; }  ///< of the files staged so far

 private:
  std::filesystem::path temporaryName(const std::string& name, const char* purpose) const;
  std::string dir_;
  std::vector<std::pair<std::filesystem::path, std::filesystem::path>> staged_;  // tmp, final
  std::size_t bytes_ = 0;
  bool committed_ = false;
};

}  // namespace vaultgraph::cli
