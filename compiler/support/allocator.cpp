#include "support/allocator.hpp"

#include <limits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace rtmor {

void keep_freed_memory_for_reuse() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_MAX, 0);
  // The largest value the int parameter takes: the heap is trimmed only when 2 GiB lie free.
  mallopt(M_TRIM_THRESHOLD, std::numeric_limits<int>::max());
#endif
}

}  // namespace rtmor
