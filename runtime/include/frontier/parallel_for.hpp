// Independent items of work on a few threads: the slices of a list, the designs of a sweep. Item i is
// computed by fn(i) on whichever thread takes it next and its result stored by index, so what the caller
// gets is the same whatever the number of threads.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <exception>
#include <thread>
#include <vector>

namespace frontier {

/// Every core of the machine (at least one).
inline int available_cores() { return static_cast<int>(std::max(1u, std::thread::hardware_concurrency())); }

/// Calls fn(i) for every i in [0, count) on up to `jobs` threads, the caller's among them (with 1 or fewer,
/// in order on the caller's). An exception thrown by fn(i) stops no other item; after every thread is done,
/// the one of the lowest i is rethrown, so which one surfaces does not depend on the threads either.
template <class Fn>
void parallel_for(std::size_t count, int jobs, Fn&& fn) {
  std::vector<std::exception_ptr> errors(count);
  std::atomic<std::size_t> next{0};
  auto work = [&] {
    for (std::size_t i; (i = next++) < count;) {
      try {
        fn(i);
      } catch (...) {
        errors[i] = std::current_exception();
      }
    }
  };
  const std::size_t threads = std::min<std::size_t>(static_cast<std::size_t>(std::max(jobs, 1)), count);
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (std::thread& t : pool) t.join();
  for (const std::exception_ptr& e : errors)
    if (e) std::rethrow_exception(e);
}

}  // namespace frontier
