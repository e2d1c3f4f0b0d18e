// configureProcessMemory(): malloc keeps freed memory and the heap is advised to use
// transparent huge pages. Checked from the kernel's side: /proc/self/smaps shows the VmFlags
// of the mapping that holds a large block ("hg" = MADV_HUGEPAGE). Its own executable, since
// it changes malloc for the whole process.
#include <catch2/catch.hpp>

#include <cstdint>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

#include "vaultgraph/engine/process_memory.hpp"
#include "vaultgraph/engine/thread_heap.hpp"

namespace {

// VmFlags of the mapping containing `address`, or "" when not found.
std::string vmFlagsOf(const void* address) {
  const auto a = reinterpret_cast<std::uintptr_t>(address);
  std::ifstream smaps("/proc/self/smaps");
  std::string line;
  bool inside = false;
  while (std::getline(smaps, line)) {
    std::uintptr_t lo = 0, hi = 0;
    char dash = 0;
    std::istringstream head(line);
    if (head >> std::hex >> lo >> dash >> hi && dash == '-') {
      inside = lo <= a && a < hi;
      continue;
    }
    if (inside && line.rfind("VmFlags:", 0) == 0) return line.substr(8);
  }
  return "";
}

std::string transparentHugePageMode() {
  std::ifstream in("/sys/kernel/mm/transparent_hugepage/enabled");
  std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  const auto open = text.find('['), close = text.find(']');
  return open == std::string::npos || close == std::string::npos
             ? ""
             : text.substr(open + 1, close - open - 1);
}

}  // namespace

TEST_CASE("process memory: a large block lands in the huge-page heap and is reused") {
  const std::size_t reserve = std::size_t(256) << 20;
  const vaultgraph::ProcessMemoryReport report = vaultgraph::configureProcessMemory(reserve);
#if defined(__GLIBC__)
  CHECK(report.mallocTuned);
#endif
  const std::string mode = transparentHugePageMode();
  INFO("transparent_hugepage mode: '" << mode << "', note: " << report.note);
  if (mode != "madvise" && mode != "always") {
    // the kernel offers no THP: nothing may be claimed
    CHECK(report.hugePageBytes == 0);
    CHECK_FALSE(report.note.empty());
    return;
  }
  CHECK(report.hugePageBytes > reserve - (std::size_t(4) << 20));
  CHECK(report.hugePageBytes <= reserve);
  // 64 MB, above glibc's default mmap threshold: without the settings it would be its own
  // mmap'd mapping without the hg flag, unmapped again on free
  const std::size_t size = std::size_t(64) << 20;
  char* block = static_cast<char*>(std::malloc(size));
  REQUIRE(block);
  std::memset(block, 1, size);
  const std::string flags = vmFlagsOf(block + size / 2);
  INFO("VmFlags: " << flags);
  CHECK(flags.find(" hg") != std::string::npos);
  // as integers: Catch would print char pointers as strings, reading the freed block
  const auto blockAddress = reinterpret_cast<std::uintptr_t>(block);
  std::free(block);
  // freed memory stays in the heap: the same block comes back
  char* again = static_cast<char*>(std::malloc(size));
  CHECK(reinterpret_cast<std::uintptr_t>(again) == blockAddress);
  std::free(again);
  // with shareHeapWithThreads() a thread allocates from the same heap: 16 MB (its middle past
  // the unaligned first 2 MiB of the heap's free top), which glibc would otherwise give from
  // the thread's own mmap'd arena without the hg flag (vaultgraph serve's graph worker)
  CHECK(vaultgraph::shareHeapWithThreads());
  std::string threadFlags;
  std::thread([&] {
    const std::size_t small = std::size_t(16) << 20;
    char* b = static_cast<char*>(std::malloc(small));
    std::memset(b, 1, small);
    threadFlags = vmFlagsOf(b + small / 2);
    std::free(b);
  }).join();
  INFO("VmFlags of a thread's block: " << threadFlags);
  CHECK(threadFlags.find(" hg") != std::string::npos);
  // idempotent: a second call reports the first call's result
  const vaultgraph::ProcessMemoryReport second = vaultgraph::configureProcessMemory();
  CHECK(second.hugePageBytes == report.hugePageBytes);
}
