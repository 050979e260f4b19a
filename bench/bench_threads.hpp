#pragma once
// What the benchmarks print about threads and memory: the threads each side may use (strata's
// own pool, the OpenMP runtime a peer library brought in) and the process's peak resident memory.

#include <dlfcn.h>
#include <sys/resource.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>

namespace strata::bench {

/// Threads strata's parallel loops (mapping::parallel_for) split work over.
inline unsigned strata_pool_threads() { return std::max(1u, std::thread::hardware_concurrency()); }

/// omp_get_max_threads() of the OpenMP runtime loaded into this process, or -1 when none is
/// (OctoMap from Debian is built without OpenMP). Looked up at run time so that the benchmarks
/// need not be compiled with -fopenmp, which would change the peers' inlined template code.
inline int openmp_max_threads() {
  using Fn = int (*)();
  const auto fn = reinterpret_cast<Fn>(dlsym(RTLD_DEFAULT, "omp_get_max_threads"));
  return fn ? fn() : -1;
}

/// "OpenMP runtime loaded, omp_get_max_threads() = N" or "no OpenMP runtime loaded".
inline std::string openmp_text() {
  const int n = openmp_max_threads();
  return n < 0 ? std::string("no OpenMP runtime loaded")
               : "OpenMP runtime loaded, omp_get_max_threads() = " + std::to_string(n);
}

/// One value of /proc/self/status ("VmHWM", "VmRSS") in bytes; 0 where the kernel has none.
inline std::size_t proc_status_bytes(const std::string& key) {
  std::ifstream in("/proc/self/status");
  for (std::string line; std::getline(in, line);) {
    if (line.compare(0, key.size() + 1, key + ":") == 0) {
      std::istringstream v(line.substr(key.size() + 1));
      std::size_t kib = 0;
      v >> kib;
      return kib * 1024;
    }
  }
  return 0;
}

/// Peak resident memory of the process since its start or the last reset_peak_memory() [bytes]:
/// VmHWM, else getrusage's ru_maxrss (which never resets).
inline std::size_t peak_memory_bytes() {
  if (const std::size_t hwm = proc_status_bytes("VmHWM")) return hwm;
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return static_cast<std::size_t>(u.ru_maxrss) * 1024;
}

/// Resets VmHWM to the current resident memory (Linux: "5" into /proc/self/clear_refs), so that
/// the next peak_memory_bytes() is the peak of one phase. False where that is not possible.
inline bool reset_peak_memory() {
  std::FILE* f = std::fopen("/proc/self/clear_refs", "w");
  if (!f) return false;
  const bool ok = std::fputs("5", f) >= 0;
  return std::fclose(f) == 0 && ok;
}

}  // namespace strata::bench
