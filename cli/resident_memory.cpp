// Resident memory from /proc (see resident_memory.hpp).
#include "resident_memory.hpp"

#include <fstream>
#include <string>

namespace vaultgraph::cli {

namespace {

std::size_t statusKilobytes(const std::string& key) {
  std::ifstream status("/proc/self/status");
  std::string line;
  while (std::getline(status, line))
    if (line.rfind(key + ":", 0) == 0) return std::stoull(line.substr(key.size() + 1));
  return 0;
}

}  // namespace

std::size_t residentBytes() {
  return statusKilobytes("VmRSS") * 1024;
}

std::size_t peakResidentBytes() {
  return statusKilobytes("VmHWM") * 1024;
}

void resetPeakResident() {
  std::ofstream("/proc/self/clear_refs") << "5";
}

}  // namespace vaultgraph::cli
