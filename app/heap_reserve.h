// A heap reserve for commands that build large meshes from a file in a fresh process.
#pragma once

#include <cstdint>

namespace mannequin::app {

// Each fresh 4 kB page costs the process a page fault (~7 us in the 2-core VM: 6,000 of them
// were a third of `centroids` on a 230k-polygon file). For an input of `input_bytes`, this
// grows the heap once by about twice that, keeps arrays below 32 MB in it (not in mappings of
// their own that are faulted page by page and unmapped on free) and advises it as transparent
// huge pages (a fault per 2 MB where the kernel allows it). Results do not change; small
// inputs, other C libraries and kernels without THP are left alone.
void ReserveHeapForInput(std::uintmax_t input_bytes);

}  // namespace mannequin::app
