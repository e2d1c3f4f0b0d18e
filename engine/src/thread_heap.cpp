// Every thread on the tuned heap (see thread_heap.hpp).
#include "vaultgraph/engine/thread_heap.hpp"

#include <cstdlib>  // defines __GLIBC__ with glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace vaultgraph {

bool shareHeapWithThreads() {
#if defined(__GLIBC__)
  return mallopt(M_ARENA_MAX, 1) == 1;
#else
  return false;
#endif
}

}  // namespace vaultgraph
