// Runs f(0) .. f(n - 1) on both cores of the machine (at most two threads, as many as it has),
// each index once, taken in order by whichever thread is free. f must be safe to call from two
// threads at once on different indices.
#pragma once

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace cogform {

template <typename F>
void ParallelFor(size_t n, const F& f) {
  std::atomic<size_t> next{0};
  std::vector<std::thread> pool;
  for (unsigned k = 0; k < std::max(1u, std::min(2u, std::thread::hardware_concurrency())); ++k)
    pool.emplace_back([&] {
      for (size_t i; (i = next++) < n;) f(i);
    });
  for (auto& th : pool) th.join();
}

}  // namespace cogform
