#include "common/allocator_tuning.hpp"

#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#endif

namespace mpsfsi {

void tune_allocator_for_large_arrays() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 30);  // blocks up to 1 GiB come from the heap
  mallopt(M_TRIM_THRESHOLD, 1 << 30);  // and are kept for reuse after free (no trim below 1 GiB)
  mallopt(M_TOP_PAD, 256 << 20);       // grow the heap in 256 MiB steps
#endif
}

}  // namespace mpsfsi
