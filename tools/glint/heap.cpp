#include "heap.hpp"

#include <malloc.h>
#include <sys/mman.h>

#include <cstdint>
#include <cstdlib>

namespace glint::cli {

void prepare_heap(size_t huge_bytes) {
  // Cube levels, lookup tables and images are large blocks allocated and
  // freed in turn. By default glibc maps each one fresh and unmaps it on
  // free, so the next faults every page in again. Keeping freed memory for
  // reuse took a 256² bake from 10.9k page faults to 7.6k.
  mallopt(M_MMAP_THRESHOLD, 256 << 20);
  mallopt(M_TRIM_THRESHOLD, 512 << 20);
  // The rest are first touches of 4 KiB pages, a few microseconds each on a
  // virtual machine. Growing the heap by one block and marking it
  // MADV_HUGEPAGE before freeing it (trimming is off, so it stays) makes
  // later blocks fault in 2 MiB at a time: 5.6k → 1.2k faults, 0.22 →
  // 0.18 s for a 256² bake (docs/performance.md). Without THP the advice is
  // ignored and nothing changes.
  if (huge_bytes == 0) return;
  void* block = std::malloc(huge_bytes);
  if (!block) return;
  constexpr uintptr_t kHuge = uintptr_t(2) << 20;
  const uintptr_t begin = (uintptr_t(block) + kHuge - 1) & ~(kHuge - 1);
  const uintptr_t end = (uintptr_t(block) + huge_bytes) & ~(kHuge - 1);
  if (end > begin) madvise(reinterpret_cast<void*>(begin), end - begin, MADV_HUGEPAGE);
  std::free(block);
}

}  // namespace glint::cli
