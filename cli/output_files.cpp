// Atomic output writing (see output_files.hpp).
#include "output_files.hpp"

#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace vaultgraph::cli {

namespace fs = std::filesystem;

std::vector<OutputFile> filesForValue(const std::string& outputName, const Value& value) {
  std::vector<OutputFile> files;
  files.push_back({outputName + ".json", value.toJson().dump(2) + "\n"});
  for (ValueExport& e : value.exports())
    files.push_back({outputName + "." + e.extension, std::move(e.bytes)});
  return files;
}

void writeFilesAtomically(const std::string& dir, const std::vector<OutputFile>& files) {
  std::error_code ec;
  fs::create_directories(dir, ec);
  if (ec) throw std::runtime_error(dir + ": cannot create directory: " + ec.message());
  std::vector<std::pair<fs::path, fs::path>> staged;  // temp -> final
  auto removeStaged = [&] {
    for (auto& [tmp, final] : staged)
      fs::remove(tmp, ec);
  };
  for (const OutputFile& f : files) {
    fs::path final = fs::path(dir) / f.name;
    fs::path tmp = fs::path(dir) / ("." + f.name + ".tmp." + std::to_string(::getpid()));
    staged.emplace_back(tmp, final);
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    out.write(f.bytes.data(), std::streamsize(f.bytes.size()));
    out.close();
    if (!out) {
      removeStaged();
      throw std::runtime_error(final.string() + ": cannot write file");
    }
  }
  for (auto& [tmp, final] : staged) {
    fs::rename(tmp, final, ec);
    if (ec) {
      removeStaged();
      throw std::runtime_error(final.string() + ": cannot rename into place: " + ec.message());
    }
  }
}

}  // namespace vaultgraph::cli
