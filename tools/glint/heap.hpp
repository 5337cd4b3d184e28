// How the glint process sets up its heap before any work: large blocks are
// kept for reuse and backed by transparent huge pages, because page faults,
// not arithmetic, were a tenth of a bake's time.
#pragma once

#include <cstddef>

namespace glint::cli {

// Call once, first thing in main. `huge_bytes` of heap are grown up front
// and marked for transparent huge pages (where the kernel offers them on
// request); none of it is touched, so it costs no memory until used.
void prepare_heap(size_t huge_bytes = size_t(96) << 20);

}  // namespace glint::cli
