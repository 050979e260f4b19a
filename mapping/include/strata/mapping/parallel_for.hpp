#pragma once
/// @file Split [0, n) over the hardware threads, evenly or as threads become free. Each index
/// is processed exactly once, so a body that writes only its own outputs gives the same result
/// as a serial loop. Shared by the map's and the estimators' per-patch and per-particle loops
/// and the exploration's rays and candidates.

#include <algorithm>
#include <atomic>
#include <cstddef>
#include <thread>
#include <vector>

namespace strata::mapping {

/// Calls fn(i) for i in [0, n), on up to hardware_concurrency threads, each taking at least
/// `grain` indices (so cheap bodies over small ranges stay serial).
template <typename Fn>
void parallel_for(std::size_t n, Fn&& fn, std::size_t grain = 4096) {
  const std::size_t threads =
      std::min<std::size_t>(std::max(1u, std::thread::hardware_concurrency()),
                            (n + grain - 1) / std::max<std::size_t>(grain, 1));
  if (threads <= 1) {
    for (std::size_t i = 0; i < n; ++i) fn(i);
    return;
  }
  std::vector<std::thread> pool;
  const std::size_t chunk = (n + threads - 1) / threads;
  for (std::size_t t = 0; t < threads; ++t) {
    const std::size_t begin = t * chunk, end = std::min(n, begin + chunk);
    pool.emplace_back([&fn, begin, end] {
      for (std::size_t i = begin; i < end; ++i) fn(i);
    });
  }
  for (auto& th : pool) th.join();
}

/// Calls fn(i) for i in [0, n) as parallel_for does, but hands the indices out `chunk` at a
/// time to whichever thread is free: for bodies that differ in cost (rays by direction,
/// candidates by how soon their check ends), where an even split leaves one thread waiting.
template <typename Fn>
void parallel_for_dynamic(std::size_t n, Fn&& fn, std::size_t chunk = 1) {
  chunk = std::max<std::size_t>(chunk, 1);
  const std::size_t threads = std::min<std::size_t>(
      std::max(1u, std::thread::hardware_concurrency()), (n + chunk - 1) / chunk);
  std::atomic<std::size_t> next{0};
  const auto work = [&] {
    for (std::size_t begin = next.fetch_add(chunk); begin < n; begin = next.fetch_add(chunk)) {
      const std::size_t end = std::min(n, begin + chunk);
      for (std::size_t i = begin; i < end; ++i) fn(i);
    }
  };
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(work);
  work();
  for (auto& th : pool) th.join();
}

}  // namespace strata::mapping
