#pragma once
/// @file Writing files so that a crash never leaves a half-written one behind.

#include <functional>
#include <iosfwd>
#include <string>
#include <string_view>

namespace strata::data {

/// Writes `path` atomically: the content goes to a temporary file in the same folder, is flushed
/// to disk, and is then renamed over `path`. Either the old file or the complete new one exists.
/// @param write fills the stream; an exception from it removes the temporary file and propagates.
/// @throws std::runtime_error naming the path when the file cannot be written, or when `path`
/// exists and is not a regular file (a folder, a device, a pipe), which the rename would replace.
void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write);

/// Convenience overload for content already in memory.
void write_file_atomically(const std::string& path, std::string_view bytes);

/// Reads a whole file. @throws std::runtime_error naming the path when it cannot be read.
std::string read_file(const std::string& path);

}  // namespace strata::data
