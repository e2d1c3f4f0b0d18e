// The process's resident memory from /proc/self/status (Linux; 0 elsewhere), for `run
// --stats`: what writing the output files costs in memory beside what the graph holds.
#pragma once

#include <cstddef>

namespace vaultgraph::cli {

/// VmRSS: resident bytes now.
std::size_t residentBytes();
/// VmHWM: the peak of resident bytes since the start or the last resetPeakResident().
std::size_t peakResidentBytes();
/// Starts a new peak at the current resident size (writes 5 to /proc/self/clear_refs).
void resetPeakResident();

}  // namespace vaultgraph::cli
