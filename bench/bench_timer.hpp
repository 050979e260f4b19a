#pragma once
// Timing harness of the benchmarks: run a body several times, keep the best and the median.

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace strata::bench {

struct Timing {
  double best_s = 0.0;
  double median_s = 0.0;
};

/// Runs `setup` (untimed) then `body` (timed) `repeat` times.
inline Timing time_it(int repeat, const std::function<void()>& setup,
                      const std::function<void()>& body) {
  std::vector<double> s;
  for (int i = 0; i < repeat; ++i) {
    setup();
    const auto t0 = std::chrono::steady_clock::now();
    body();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  }
  std::sort(s.begin(), s.end());
  return {s.front(), s[s.size() / 2]};
}

}  // namespace strata::bench
