// The tuned heap for a host whose evaluations run on a thread of their own (`vaultgraph
// serve`'s graph worker). configureProcessMemory() (process_memory.hpp) tunes glibc's main
// heap; another thread allocates from an arena of its own (mmap'd, 4 KiB pages, not advised
// for huge pages) unless every thread is told to share the main heap. On a virtual machine a
// 4 KiB first-touch fault costs 11-12 us (measured here), and until the cache's history of a
// node is full (its last 8 outputs, cache.hpp) every slider move's values are fresh memory (a
// 10^5-vertex network ~18 MB): ~4,300 faults per move.
#pragma once

namespace vaultgraph {

/// Every thread allocates from the tuned heap (glibc's M_ARENA_MAX = 1). Not for hosts with
/// many allocating threads (a sweep's jobs would share one heap's lock). Call before the
/// threads start, after configureProcessMemory(); true when done (glibc only).
bool shareHeapWithThreads();

}  // namespace vaultgraph
