// Heap warmth for a host that evaluates in bursts with idle time between them (`vaultgraph
// serve` between two requests): the idle time maps the memory the next burst will take, so
// that the burst does not pay first-touch page faults. Fresh memory is what costs on a virtual
// machine: the host backs a guest's page at its first touch (measured here: a 2 MiB page
// 0.1 ms when the guest had it before, 3-4 ms when new to it; a 4 KiB page 11-12 us), and
// after each slider move the cache keeps the move's values (a 10^5-vertex network ~18 MB), so
// every move takes fresh memory. Needs configureProcessMemory() (process_memory.hpp), whose
// heap keeps freed memory mapped; without it everything here does nothing.
#pragma once

#include <cstddef>
#include <functional>

namespace vaultgraph {

/// True when configureProcessMemory() tuned glibc's malloc in this process.
bool processMallocTuned();

/// For a host whose evaluations run on a thread of their own (`vaultgraph serve`'s graph
/// worker): every thread allocates from the tuned heap (glibc's M_ARENA_MAX = 1). Otherwise a
/// thread's blocks below 64 MiB come from an arena of its own (mmap'd, 4 KiB pages, not
/// advised): at 10^5 vertices ~4,300 first-touch faults (17 MB) per slider move, +9-12 % of
/// the engine's time. Not for hosts with many allocating threads (a sweep's jobs would share
/// one heap's lock). Call before the threads start; true when done (tuned glibc malloc only).
bool shareHeapWithThreads();

/// Bytes malloc has handed out and not had back (glibc's mallinfo2 uordblks; 0 elsewhere).
std::size_t heapBytesInUse();

/// Maps `bytes` of the heap's free memory now: one block allocated, one byte per page
/// written, freed. It comes from the free top of the heap (or a free block as large that was
/// in use before) and stays mapped after the free, so the next allocations there fault
/// nothing; it stays resident (RSS). `stop`, when given, is asked every 2 MiB: true ends the
/// warming there (new work arrived). Returns the bytes touched (0: nothing done).
std::size_t warmHeap(std::size_t bytes, const std::function<bool()>& stop = {});

/// warmHeap's policy: begin() when work arrives after idle time, end() when it is done and
/// nothing waits. end() warms twice the bytes the burst kept (in use after minus before: e.g.
/// the values the cache keeps), at least kMinBytes, at most kMaxBytes.
class HeapWarmer {
 public:
  static constexpr std::size_t kMinBytes = std::size_t(8) << 20;
  static constexpr std::size_t kMaxBytes = std::size_t(512) << 20;
  void begin() { inUse_ = heapBytesInUse(); }
  std::size_t end(const std::function<bool()>& stop = {});

 private:
  std::size_t inUse_ = 0;
};

}  // namespace vaultgraph
