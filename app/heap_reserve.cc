#include "app/heap_reserve.h"

#include <algorithm>
#include <cstddef>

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
  const auto probe_address = reinterpret_cast<std::uintptr_t>(probe);
  free(probe);
  const auto after = reinterpret_cast<std::uintptr_t>(sbrk(0));
  const std::uintptr_t start = (before + kHugePage - 1) & ~(kHugePage - 1);
  if (probe == nullptr || after <= start + kHugePage) return;
  madvise(reinterpret_cast<void*>(start), after - start, MADV_HUGEPAGE);
  // The free top of the heap now begins at the probe's chunk (its header is two words before
  // it). Splitting the probe off the top wrote the next chunk's header 2 MB above it, before
  // the advice: that 4 kB page gave its whole 2 MB range a page table of small pages (512
  // faults at 32k polygons). A block that ends at the first huge page above that header is
  // kept for the life of the process (address space only: only that one page is touched), so
  // that the next arrays start on huge pages.
  const std::uintptr_t chunk = probe_address - 2 * sizeof(std::size_t);
  const std::uintptr_t touched = probe_address + kHugePage + 2 * sizeof(std::size_t);
  const std::uintptr_t first_clean = (touched + kHugePage - 1) & ~(kHugePage - 1);
  if (after <= first_clean + kHugePage) return;
  void* filler = malloc(first_clean - chunk - sizeof(std::size_t));
  if (reinterpret_cast<std::uintptr_t>(filler) != probe_address) free(filler);
#else
  (void)input_bytes;
#endif
}

}  // namespace mannequin::app
