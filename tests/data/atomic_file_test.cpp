#include <gtest/gtest.h>
#include <sys/stat.h>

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

// The rename would replace what is there: a named pipe (as a device node, /dev/full, was
// replaced when run as root) or a folder stays, and the write is an error naming it.
TEST(AtomicFile, WhatIsNotARegularFileIsNeverReplaced) {
  const auto dir = test::temp_dir("atomic_special");
  const std::string fifo = (dir / "pipe").string();
  ASSERT_EQ(::mkfifo(fifo.c_str(), 0600), 0);
  const std::string folder = (dir / "folder").string();
  std::filesystem::create_directory(folder);
  for (const std::string& path : {fifo, folder}) {
    try {
      write_file_atomically(path, std::string_view("x"));
      ADD_FAILURE() << path << " was written";
    } catch (const std::runtime_error& e) {
      EXPECT_NE(std::string(e.what()).find("not a regular file"), std::string::npos) << e.what();
    }
  }
  EXPECT_TRUE(std::filesystem::is_fifo(fifo));
  EXPECT_TRUE(std::filesystem::is_directory(folder));
  // A regular file is replaced, through a symbolic link too.
  const std::string file = (dir / "f.txt").string(), link = (dir / "link").string();
  write_file_atomically(file, std::string_view("old"));
  std::filesystem::create_symlink(file, link);
  write_file_atomically(link, std::string_view("new"));
  EXPECT_EQ(read_file(link), "new");
}

}  // namespace
}  // namespace strata::data
