// Atomic output writing (see output_files.hpp).
#include "output_files.hpp"

#include <unistd.h>

#include <fstream>
#include <stdexcept>

#include "json_writer.hpp"

namespace vaultgraph::cli {

namespace fs = std::filesystem;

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

void StagedFiles::stage(const std::string& name, const std::function<void(std::ostream&)>& write) {
  fs::path final = fs::path(dir_) / name;
  fs::path tmp = fs::path(dir_) / ("." + name + ".tmp." + std::to_string(::getpid()));
  staged_.emplace_back(tmp, final);
  std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
  if (out) write(out);
  out.close();
  if (!out) throw std::runtime_error(final.string() + ": cannot write file");
}

void StagedFiles::stageValue(const std::string& outputName, const Value& value) {
  stage(outputName + ".json", [&](std::ostream& out) {
    writeJson(out, value.toJson());
    out << '\n';
  });
  for (const ValueExport& e : value.exports())
    stage(outputName + "." + e.extension, e.write);
}

void StagedFiles::commit() {
  std::error_code ec;
  for (auto& [tmp, final] : staged_) {
    fs::rename(tmp, final, ec);
    if (ec)
      throw std::runtime_error(final.string() + ": cannot rename into place: " + ec.message());
  }
  committed_ = true;
}

}  // namespace vaultgraph::cli
