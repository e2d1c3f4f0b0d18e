// configureProcessMemory(): glibc malloc settings plus a huge-page-advised heap reservation.
//
// How it works (glibc): with M_MMAP_MAX = 0 every block, however large, comes from the main
// heap (brk), and with M_TRIM_THRESHOLD = -1 the heap never shrinks, so freed blocks are
// reused instead of unmapped and faulted in again (the main heap: other threads allocate from
// arenas of their own unless shareHeapWithThreads(), thread_heap.hpp). Then one block of `reserve`
// bytes is allocated, its pages advised MADV_HUGEPAGE, and freed: it merges into the heap's top
// chunk, so later allocations are carved out of that advised range and their first touch maps 2 MiB
// pages. Nothing of the reservation is touched, so it costs address space, not memory.
#include "vaultgraph/engine/process_memory.hpp"

#include <cstdint>
#include <cstdlib>
#include <fstream>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

// Under AddressSanitizer its own allocator replaces glibc's malloc: the settings do nothing
// and the reservation would be poisoned and quarantined byte by byte (about 5 s per process
// start for the default 6 GiB), so both are skipped.
#if defined(__SANITIZE_ADDRESS__)
#define VAULTGRAPH_ASAN 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define VAULTGRAPH_ASAN 1
#endif
#endif

namespace vaultgraph {

namespace {

#if defined(__GLIBC__) && !defined(VAULTGRAPH_ASAN)
constexpr std::size_t kHugePage = std::size_t(2) << 20;

std::size_t defaultReserve() {
  const long pages = sysconf(_SC_PHYS_PAGES);
  const long pageSize = sysconf(_SC_PAGESIZE);
  std::size_t physical =
      pages > 0 && pageSize > 0 ? std::size_t(pages) * std::size_t(pageSize) : std::size_t(4) << 30;
  const std::size_t cap = std::size_t(8) << 30;
  return physical / 4 < cap ? physical / 4 : cap;
}

// "always [madvise] never" -> the bracketed mode.
std::string transparentHugePageMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = text.find('['), close = text.find(']');
  if (open == std::string::npos || close == std::string::npos || close < open) return "";
  return text.substr(open + 1, close - open - 1);
}
#endif

}  // namespace

ProcessMemoryReport configureProcessMemory(std::size_t reserveBytes) {
  static bool done = false;
  static ProcessMemoryReport report;
  if (done) return report;
  done = true;
#if defined(VAULTGRAPH_ASAN)
  (void)reserveBytes;
  report.note = "address sanitizer: its allocator replaces malloc, left as it is";
#elif defined(__GLIBC__)
  report.mallocTuned = mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, -1) == 1 &&
                       mallopt(M_TOP_PAD, 64 << 20) == 1;
  const std::string mode = transparentHugePageMode();
  if (mode != "madvise" && mode != "always") {
    report.note = "transparent huge pages unavailable (mode '" + mode + "')";
    return report;
  }
  const std::size_t reserve = reserveBytes ? reserveBytes : defaultReserve();
  void* block = std::malloc(reserve);
  if (!block) {
    report.note = "could not reserve heap address space";
    return report;
  }
  const auto begin = (reinterpret_cast<std::uintptr_t>(block) + kHugePage - 1) & ~(kHugePage - 1);
  const auto end = (reinterpret_cast<std::uintptr_t>(block) + reserve) & ~(kHugePage - 1);
  if (end > begin && madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE) == 0)
    report.hugePageBytes = end - begin;
  else
    report.note = "madvise(MADV_HUGEPAGE) failed";
  std::free(block);
#else
  (void)reserveBytes;
  report.note = "not glibc: malloc left as it is";
#endif
  return report;
}

}  // namespace vaultgraph
