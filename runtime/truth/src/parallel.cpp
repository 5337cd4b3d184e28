#include "glint/truth/parallel.hpp"

#include <atomic>
#include <exception>
#include <limits>
#include <mutex>

#include "glint/base/thread_pool.hpp"
#include "random.hpp"

namespace glint::truth {

void for_each_pixel(size_t count, int threads, const std::function<void(size_t index)>& fn) {
  // Indices above the lowest failure so far are skipped; the lowest failing
  // index overall is never skipped (the bound only ever holds failed
  // indices), so the rethrown error is the same for any thread count.
  std::atomic<size_t> lowest_failure{std::numeric_limits<size_t>::max()};
  std::mutex mutex;
  std::exception_ptr error;
  glint::parallel_for(count, threads, [&](size_t i) {
    if (i > lowest_failure.load()) return;
    try {
      fn(i);
    } catch (...) {
      std::lock_guard lock(mutex);
      if (i < lowest_failure.load()) {
        lowest_failure.store(i);
        error = std::current_exception();
      }
    }
  });
  if (error) std::rethrow_exception(error);
}

uint64_t pixel_seed(uint64_t base, uint64_t index) { return detail::splitmix64(detail::splitmix64(base) ^ index); }

}  // namespace glint::truth
