// Minimal parallel-for over indices. Results go into per-index slots chosen
// by the caller, so output order never depends on scheduling.
#pragma once

#include <cstddef>
#include <functional>

namespace glint {

// Runs fn(i) for i in [0, n) on `threads` workers (0: hardware concurrency).
void parallel_for(size_t n, int threads, const std::function<void(size_t)>& fn);

int default_thread_count();

}  // namespace glint
