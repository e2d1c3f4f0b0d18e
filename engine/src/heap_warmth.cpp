// Heap warmth between bursts of work (see heap_warmth.hpp).
#include "vaultgraph/engine/heap_warmth.hpp"

#include <algorithm>
#include <cstdlib>

#if defined(__GLIBC__)
#include <malloc.h>
#include <unistd.h>
#endif

namespace vaultgraph {

bool shareHeapWithThreads() {
#if defined(__GLIBC__)
  return processMallocTuned() && mallopt(M_ARENA_MAX, 1) == 1;
#else
  return false;
#endif
}

std::size_t heapBytesInUse() {
#if defined(__GLIBC__)
  return processMallocTuned() ? mallinfo2().uordblks : 0;
#else
  return 0;
#endif
}

std::size_t warmHeap(std::size_t bytes, const std::function<bool()>& stop) {
#if defined(__GLIBC__)
  // untuned, glibc would map a large block apart and unmap it at the free
  if (!processMallocTuned() || bytes == 0) return 0;
  auto* block = static_cast<volatile char*>(std::malloc(bytes));
  if (!block) return 0;
  const std::size_t page = std::size_t(sysconf(_SC_PAGESIZE));
  constexpr std::size_t kAsk = std::size_t(2) << 20;  // how often `stop` is asked
  std::size_t touched = 0;
  for (; touched < bytes; touched += page) {
    if (stop && touched > 0 && touched % kAsk == 0 && stop()) break;
    block[touched] = 0;
  }
  std::free(const_cast<char*>(block));
  return std::min(touched, bytes);
#else
  (void)bytes;
  (void)stop;
  return 0;
#endif
}

std::size_t HeapWarmer::end(const std::function<bool()>& stop) {
  const std::size_t now = heapBytesInUse();
  const std::size_t kept = now > inUse_ ? now - inUse_ : 0;
  return warmHeap(std::clamp(2 * kept, kMinBytes, kMaxBytes), stop);
}

}  // namespace vaultgraph
