// Process-wide memory settings for programs that own their process (the CLI, benchmarks,
// batch hosts). Large graphs allocate and free hundreds of MB per evaluation; on virtual
// machines a 4 KiB first-touch page fault can cost 10-20 us (~4 s per GB), more than the
// computation itself. configureProcessMemory() makes glibc's malloc keep freed memory and
// backs the heap with transparent huge pages (2 MiB pages: 512x fewer faults), so memory
// freed by one node is reused by the next without new faults. See docs/performance.md.
//
// It changes malloc for the whole process: a library must not call it on its host's behalf.
// Call it once, early (before threads start), from main(). Not thread-safe.
#pragma once

#include <cstddef>
#include <string>

namespace vaultgraph {

/// What configureProcessMemory() did.
struct ProcessMemoryReport {
  bool mallocTuned = false;       ///< glibc malloc: no trimming, large blocks from the heap
  std::size_t hugePageBytes = 0;  ///< heap bytes advised to use transparent huge pages
  std::string note;               ///< why something was not done (empty if all was)
};

/// Tunes malloc (glibc only; elsewhere a no-op that says so) and advises `reserveBytes` of
/// heap (default: a quarter of physical memory, at most 8 GiB; address space only, nothing
/// is touched) to use transparent huge pages when the kernel allows it (`madvise` or
/// `always` in /sys/kernel/mm/transparent_hugepage/enabled). Idempotent.
ProcessMemoryReport configureProcessMemory(std::size_t reserveBytes = 0);

}  // namespace vaultgraph
