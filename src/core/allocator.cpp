#include "scribble/allocator.hpp"

#include <climits>

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace scribble {

bool keep_freed_memory() {
#if defined(__GLIBC__)
  // No mmap'ed blocks (they are unmapped on free), and no trimming of the heap's top short
  // of 2 GiB free there.
  return mallopt(M_MMAP_MAX, 0) == 1 && mallopt(M_TRIM_THRESHOLD, INT_MAX) == 1;
#else
  return false;
#endif
}

}  // namespace scribble
