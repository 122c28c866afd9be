// parallel_for: runs independent work items on a few std::threads. Items are claimed one at a time from an
// atomic counter, so uneven items balance; results must be written per item so they do not depend on the
// thread count. The default worker count is the hardware's unless the process sets another (the
// RELIEVO_THREADS environment variable of the command-line tool).
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <mutex>
#include <thread>
#include <vector>

namespace relievo {

namespace parallel_detail {
inline std::atomic<unsigned> default_threads{0};  // 0 = the hardware's
}

/// The default worker count: the one set by set_default_thread_count, else the hardware's, at least 1.
inline unsigned default_thread_count() {
  const unsigned set = parallel_detail::default_threads.load(std::memory_order_relaxed);
  return set ? set : std::max(1u, std::thread::hardware_concurrency());
}

/// Sets the worker count that parallel_for uses when given 0 threads; 0 restores the hardware's.
inline void set_default_thread_count(unsigned threads) {
  parallel_detail::default_threads.store(threads, std::memory_order_relaxed);
}

/// Calls body(i) for every i in [0, count) on up to `threads` threads (0 = default_thread_count()).
/// The first exception thrown by any body is rethrown on the calling thread after all workers stop.
template <class Body>
void parallel_for(size_t count, unsigned threads, Body&& body) {
  if (threads == 0) threads = default_thread_count();
  threads = unsigned(std::min<size_t>(threads, count));
  if (threads <= 1) {
    for (size_t i = 0; i < count; ++i) body(i);
    return;
  }
  std::atomic<size_t> next{0};
  std::atomic<bool> failed{false};
  std::exception_ptr error;
  std::mutex error_mutex;
  auto worker = [&] {
    for (size_t i; !failed.load(std::memory_order_relaxed) && (i = next.fetch_add(1)) < count;) {
      try {
        body(i);
      } catch (...) {
        std::lock_guard lock(error_mutex);
        if (!error) error = std::current_exception();
        failed = true;
      }
    }
  };
  std::vector<std::thread> pool;
  pool.reserve(threads - 1);
  for (unsigned t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();
  for (auto& thread : pool) thread.join();
  if (error) std::rethrow_exception(error);
}

}  // namespace relievo
