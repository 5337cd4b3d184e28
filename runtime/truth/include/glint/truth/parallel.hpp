// Tracing many pixels at once: a parallel loop over pixel indices whose
// results go into per-pixel slots, so they never depend on the thread count.
#pragma once

#include <cstddef>
#include <cstdint>
#include <functional>

namespace glint::truth {

// Runs fn(i) for every i in [0, count) on `threads` workers (0: all cores).
// fn must write only state owned by index i. If calls throw, the exception of
// the lowest failing index is rethrown after all workers have stopped (the
// remaining indices are skipped), so even errors do not depend on scheduling.
void for_each_pixel(size_t count, int threads, const std::function<void(size_t index)>& fn);

// A per-pixel seed for integrate_lobe: a hash of (base, index), so that every
// pixel has its own independent stream whatever order pixels run in.
uint64_t pixel_seed(uint64_t base, uint64_t index);

}  // namespace glint::truth
