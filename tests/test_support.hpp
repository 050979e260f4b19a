#pragma once
// Shared helpers of the test suites: where the third-party data is, and small assertions.

#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <optional>
#include <stdexcept>
#include <string>
#include <system_error>
#include <vector>

namespace strata::test {

/// Folder `name` under the shared data directory (STRATA_DATA_DIR, else the path CMake compiled
/// in), or nullopt when it is absent; tests then skip with a message naming where they looked.
inline std::optional<std::string> shared_data(const std::string& name) {
  const char* env = std::getenv("STRATA_DATA_DIR");
  const std::string root = env && *env ? env : STRATA_DEFAULT_DATA_DIR;
  const std::filesystem::path p = std::filesystem::path(root) / name;
  if (!std::filesystem::is_directory(p)) return std::nullopt;
  return p.string();
}

inline std::string missing_data_message(const std::string& name) {
  const char* env = std::getenv("STRATA_DATA_DIR");
  return "shared data folder '" + name + "' not found under " +
         std::string(env && *env ? env : STRATA_DEFAULT_DATA_DIR) +
         " (set STRATA_DATA_DIR to run this test)";
}

namespace detail {
// The folders temp_dir() made in this process, removed when it ends, unless a test failed
// (they are then left for a look; STRATA_KEEP_TEST_DIRS=1 keeps them always). Constructed on
// the first temp_dir() call, after googletest's UnitTest, so destroyed before it.
struct TempDirs {
  std::vector<std::filesystem::path> dirs;
  ~TempDirs() {
    const char* keep = std::getenv("STRATA_KEEP_TEST_DIRS");
    if ((keep && *keep && std::string(keep) != "0") || ::testing::UnitTest::GetInstance()->Failed())
      return;
    for (const std::filesystem::path& p : dirs) {
      std::error_code ec;
      std::filesystem::remove_all(p, ec);
    }
  }
};
inline TempDirs& temp_dirs() {
  static TempDirs dirs;
  return dirs;
}
}  // namespace detail

/// A fresh, empty temporary folder for one test. The process id is in its name, so that two
/// test runs on one machine (two clones, or ctest -j) never share one.
inline std::filesystem::path temp_dir(const std::string& name) {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("strata_test_" + name + "_" + info->test_suite_name() + "_" +
                                   info->name() + "_" + std::to_string(::getpid()));
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  detail::temp_dirs().dirs.push_back(p);
  return p;
}

/// Runs `fn`, expects std::invalid_argument, and returns its message (a test failure when none).
template <typename Fn>
std::string invalid_argument_message(Fn&& fn) {
  try {
    fn();
  } catch (const std::invalid_argument& e) {
    return e.what();
  }
  ADD_FAILURE() << "no std::invalid_argument";
  return {};
}

/// The message is one line and names `part`.
inline void expect_one_line_with(const std::string& message, const std::string& part) {
  EXPECT_NE(message.find(part), std::string::npos) << message;
  EXPECT_EQ(message.find('\n'), std::string::npos) << message;
}

}  // namespace strata::test
