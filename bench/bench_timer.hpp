#pragma once
// Timing harness of the benchmarks: run a body several times, keep the best and the median, and
// how many cores it kept busy (process CPU time over wall time).

#include <time.h>

#include <algorithm>
#include <chrono>
#include <functional>
#include <vector>

namespace strata::bench {

struct Timing {
  double best_s = 0.0;
  double median_s = 0.0;
  /// Process CPU time / wall time over all repetitions: about 1 for a body that runs on one
  /// thread, up to the number of threads it really used (other processes do not count).
  double cpu_per_wall = 0.0;
  /// Median of the process CPU time per run [s]: for a serial body on a loaded machine the
  /// steadier figure, as time other processes take is not in it.
  double cpu_median_s = 0.0;
};

/// CPU time of all threads of this process [s].
inline double process_cpu_seconds() {
  timespec ts{};
  clock_gettime(CLOCK_PROCESS_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

/// Runs `setup` (untimed) then `body` (timed) `repeat` times. The median is the statistic the
/// side-by-side tables compare: both sides of a comparison run with the same `repeat`.
inline Timing time_it(int repeat, const std::function<void()>& setup,
                      const std::function<void()>& body) {
  std::vector<double> s, c;
  double wall = 0.0, cpu = 0.0;
  for (int i = 0; i < repeat; ++i) {
    setup();
    const double c0 = process_cpu_seconds();
    const auto t0 = std::chrono::steady_clock::now();
    body();
    s.push_back(std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
    c.push_back(process_cpu_seconds() - c0);
    cpu += c.back();
    wall += s.back();
  }
  std::sort(s.begin(), s.end());
  std::sort(c.begin(), c.end());
  // The median of an even count is the mean of the middle two, so that repeat 2 is not the worst.
  const std::size_t n = s.size();
  auto median = [n](const std::vector<double>& v) {
    return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
  };
  return {s.front(), median(s), wall > 0.0 ? cpu / wall : 0.0, median(c)};
}

}  // namespace strata::bench
