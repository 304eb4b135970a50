#include "common/allocator_tuning.hpp"

#include <climits>
#include <cstdint>
#include <cstdio>
#include <cstring>
#include <cstdlib>  // defines __GLIBC__ on glibc

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#endif

namespace mpsfsi {

namespace {

#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
// The address range of the main heap ("[heap]" in /proc/self/maps); false if not found.
bool heap_range(std::uintptr_t& lo, std::uintptr_t& hi) {
  std::FILE* f = std::fopen("/proc/self/maps", "r");
  if (!f) return false;
  char line[512];
  bool found = false;
  while (std::fgets(line, sizeof line, f)) {
    unsigned long a = 0, b = 0;  // NOLINT(google-runtime-int): the format of sscanf's %lx
    if (std::sscanf(line, "%lx-%lx", &a, &b) == 2 && std::strstr(line, "[heap]")) {
      lo = a;
      hi = b;
      found = true;
      break;
    }
  }
  std::fclose(f);
  return found;
}
#endif

}  // namespace

void tune_allocator_for_large_arrays() {
#if defined(__GLIBC__)
  mallopt(M_MMAP_THRESHOLD, 1 << 30);  // blocks up to 1 GiB come from the heap
  mallopt(M_TRIM_THRESHOLD, INT_MAX);  // and are kept for reuse after free (no trim below 2 GiB)
  mallopt(M_TOP_PAD, 256 << 20);       // grow the heap in 256 MiB steps
#if defined(MADV_HUGEPAGE)
  if (std::getenv("MPSFSI_NO_HUGEPAGES")) return;
  // Reserve the first GiB of heap address space now (virtual only: nothing is touched) and
  // advise transparent huge pages for it, so that first touches fault 2 MiB at a time.
  // (volatile: a compiler may otherwise drop the unused malloc/free pair)
  void* volatile p = std::malloc(std::size_t{768} << 20);
  std::free(p);
  std::uintptr_t lo = 0, hi = 0;
  if (heap_range(lo, hi)) madvise(reinterpret_cast<void*>(lo), hi - lo, MADV_HUGEPAGE);
#endif
#endif
}

}  // namespace mpsfsi
