#pragma once
// Shared by the fuzz targets: the readers take paths, so each input is written to a file in a
// folder of this process's own (unique per process, reused across inputs), and the one exception
// type a reader documents for bad input is the expected, clean outcome.

#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <stdexcept>
#include <string>

namespace strata::fuzz {

/// $TMPDIR (else /tmp)/strata_fuzz_<target>_<pid>, created on first use; removed again when the
/// process ends normally (a crashing input stays there, next to the artifact libFuzzer writes).
inline const std::filesystem::path& scratch_dir(const std::string& target) {
  struct Dir {
    std::filesystem::path path;
    explicit Dir(const std::string& t)
        : path(std::filesystem::temp_directory_path() /
               ("strata_fuzz_" + t + "_" + std::to_string(::getpid()))) {
      std::filesystem::remove_all(path);
      std::filesystem::create_directories(path);
    }
    ~Dir() {
      std::error_code ec;
      std::filesystem::remove_all(path, ec);
    }
  };
  static const Dir dir(target);
  return dir.path;
}

/// Writes `size` bytes to `path` (replacing it); throws std::runtime_error if that fails, which
/// is a problem of the machine, not of the reader, and so is not caught by the targets.
inline void write_bytes(const std::filesystem::path& path, const std::uint8_t* data,
                        std::size_t size) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out.write(reinterpret_cast<const char*>(data), static_cast<std::streamsize>(size));
  out.close();
  if (!out) throw std::runtime_error("fuzz: cannot write " + path.string());
}

/// The input as file `name` in the target's scratch folder; returns its path.
inline std::string input_file(const std::string& target, const std::string& name,
                              const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path p = scratch_dir(target) / name;
  write_bytes(p, data, size);
  return p.string();
}

/// A property of a reader's result does not hold: says which, then aborts like a crash would.
[[noreturn]] inline void broken(const std::string& what) {
  std::fprintf(stderr, "fuzz: %s\n", what.c_str());
  std::abort();
}

}  // namespace strata::fuzz
