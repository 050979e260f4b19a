#include <gtest/gtest.h>

#include <filesystem>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>

#include "test_support.hpp"

namespace strata::data {
namespace {

TEST(AtomicFile, FailedWriteKeepsTheOldFileAndLeavesNoTemporary) {
  const auto dir = test::temp_dir("atomic");
  const std::string path = (dir / "f.txt").string();
  write_file_atomically(path, std::string_view("old content"));
  EXPECT_THROW(write_file_atomically(path,
                                     [](std::ostream& out) {
                                       out << "half of the new";
                                       throw std::runtime_error("writer died");
                                     }),
               std::runtime_error);
  EXPECT_EQ(read_file(path), "old content");
  int files = 0;
  for ([[maybe_unused]] const auto& e : std::filesystem::directory_iterator(dir)) ++files;
  EXPECT_EQ(files, 1);
}

TEST(AtomicFile, UnwritableFolderIsAClearError) {
  try {
    write_file_atomically("/nonexistent_folder_strata/x.bin", std::string_view("x"));
    FAIL();
  } catch (const std::runtime_error& e) {
    EXPECT_NE(std::string(e.what()).find("nonexistent_folder_strata"), std::string::npos);
  }
  EXPECT_THROW(read_file("/nonexistent_folder_strata/x.bin"), std::runtime_error);
}

}  // namespace
}  // namespace strata::data
