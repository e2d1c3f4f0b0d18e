// Atomic output writing (see output_files.hpp).
#include "output_files.hpp"

#include <unistd.h>

#include <algorithm>
#include <fstream>
#include <stdexcept>

#include "output_formats.hpp"
#include "vaultgraph/engine/json_text.hpp"

namespace vaultgraph::cli {

namespace fs = std::filesystem;

namespace {

/// Why `target` cannot be replaced by a renamed file, or "" when it can (absent, or a file).
std::string occupiedReason(const fs::path& target) {
  std::error_code ec;
  const fs::file_status s = fs::symlink_status(target, ec);
  if (ec || !fs::exists(s)) return "";
  if (fs::is_directory(s)) return "a directory is in the way";
  if (!fs::is_regular_file(s) && !fs::is_symlink(s))
    return "something other than a file is in the way";
  return "";
}

}  // namespace

StagedFiles::StagedFiles(std::string dir) : dir_(std::move(dir)) {
  std::error_code ec;
  fs::create_directories(dir_, ec);
  if (ec) throw std::runtime_error(dir_ + ": cannot create directory: " + ec.message());
}

StagedFiles::~StagedFiles() {
  if (committed_) return;
  std::error_code ec;
  for (auto& [tmp, final] : staged_)
    fs::remove(tmp, ec);
}

fs::path StagedFiles::temporaryName(const std::string& name, const char* purpose) const {
  return fs::path(dir_) / ("." + name + "." + purpose + "." + std::to_string(::getpid()));
}

void StagedFiles::stage(const std::string& name, const std::function<void(std::ostream&)>& write) {
  fs::path final = fs::path(dir_) / name;
  fs::path tmp = temporaryName(name, "tmp");
  staged_.emplace_back(tmp, final);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  try {
    if (out) write(out);
  } catch (const std::exception& e) {
    throw std::runtime_error(final.string() + ": cannot write file: " + e.what());
  }
  out.close();
  if (!out) throw std::runtime_error(final.string() + ": cannot write file");
  std::error_code ec;
  bytes_ += fs::file_size(tmp, ec);
}

std::vector<std::string> StagedFiles::stageValue(const std::string& outputName, const Value& value,
                                                 const std::vector<std::string>& formats) {
  auto chosen = [&](const std::string& f) {
    return std::find(formats.begin(), formats.end(), f) != formats.end();
  };
  std::vector<ValueExport> exports = value.exports();
  std::vector<std::string> missing = formats;  // what the value turns out not to know
  auto known = [&](const std::string& f) {
    missing.erase(std::remove(missing.begin(), missing.end(), f), missing.end());
  };
  if (chosen("json")) {
    known("json");
    auto streamed = std::find_if(exports.begin(), exports.end(),
                                 [](const ValueExport& e) { return e.extension == "json"; });
    if (streamed != exports.end()) {
      stage(outputName + ".json", streamed->write);
    } else {
      stage(outputName + ".json", [&](std::ostream& out) {
        writeJson(out, value.toJson());
        out << '\n';
      });
    }
  }
  for (const ValueExport& e : exports)
    if (e.extension != "json" && chosen(formatOf(e))) {
      known(formatOf(e));
      stage(outputName + "." + e.extension, e.write);
    }
  return missing;
}

void StagedFiles::commit() {
  // Every target is checked before the first rename, so the usual failure (a directory in
  // the way) changes nothing. Files already there are moved aside rather than overwritten, so
  // a rename failing midway can still put everything back as it was.
  for (auto& [tmp, final] : staged_)
    if (std::string why = occupiedReason(final); !why.empty())
      throw std::runtime_error(final.string() + ": cannot write file: " + why);
  struct Step {
    fs::path tmp, final, backup;  // backup empty: the target did not exist
    bool placed = false;
  };
  std::vector<Step> steps;
  auto rollBack = [&] {
    std::error_code ignored;
    for (auto it = steps.rbegin(); it != steps.rend(); ++it) {
      if (it->placed) fs::rename(it->final, it->tmp, ignored);
      if (!it->backup.empty()) fs::rename(it->backup, it->final, ignored);
    }
  };
  std::error_code ec;
  for (auto& [tmp, final] : staged_) {
    Step step{tmp, final, {}};
    if (fs::exists(fs::symlink_status(final, ec))) {
      step.backup = temporaryName(final.filename().string(), "old");
      fs::rename(final, step.backup, ec);
      if (ec) {
        rollBack();
        throw std::runtime_error(final.string() + ": cannot replace file: " + ec.message());
      }
    }
    steps.push_back(step);
    fs::rename(tmp, final, ec);
    if (ec) {
      rollBack();
      throw std::runtime_error(final.string() + ": cannot rename into place: " + ec.message());
    }
    steps.back().placed = true;
  }
  for (const Step& s : steps)
    if (!s.backup.empty()) fs::remove(s.backup, ec);
  committed_ = true;
}

}  // namespace vaultgraph::cli
