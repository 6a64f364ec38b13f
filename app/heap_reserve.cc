#include "app/heap_reserve.h"

#include <algorithm>

#if defined(__GLIBC__)
#include <malloc.h>
#include <sys/mman.h>
#include <unistd.h>
#endif

namespace mannequin::app {

void ReserveHeapForInput(std::uintmax_t input_bytes) {
#if defined(__GLIBC__) && defined(MADV_HUGEPAGE)
  constexpr std::uintmax_t kHugePage = std::uintmax_t{2} << 20;
  // Below a huge page of input the faults are not worth a reserve.
  if (input_bytes < kHugePage) return;
  // The arrays of a parsed mesh take about its file's size; twice that covers the edge-loop
  // tables. Untouched parts of the reserve cost address space only.
  const std::uintmax_t reserve =
      std::min<std::uintmax_t>(2 * input_bytes + 8 * kHugePage, std::uintmax_t{1} << 31);
  // glibc's limit for the mmap threshold (HEAP_MAX_SIZE / 2 on 64-bit).
  constexpr int kMmapThreshold = 32 << 20;
  if (mallopt(M_MMAP_THRESHOLD, kMmapThreshold) == 0) return;
  mallopt(M_TRIM_THRESHOLD, static_cast<int>(reserve));
  mallopt(M_TOP_PAD, static_cast<int>(reserve));
  // One allocation larger than the free top of the heap makes malloc extend it by the pad
  // (volatile: a malloc/free pair that is not used may be optimised away).
  const auto before = reinterpret_cast<std::uintptr_t>(sbrk(0));
  void* volatile probe = malloc(kHugePage);
  free(probe);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t start = (before + kHugePage - 1) & ~(kHugePage - 1);
  if (after > start + kHugePage) {
    madvise(reinterpret_cast<void*>(start), after - start, MADV_HUGEPAGE);
  }
#else
  (void)input_bytes;
#endif
}

}  // namespace mannequin::app
