#include <fcntl.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>

namespace strata::data {
namespace {

std::runtime_error io_error(const std::string& what, const std::string& path) {
  return std::runtime_error(what + " " + path + ": " + std::strerror(errno));
}

// fsync so that the rename below never exposes a file whose data is still only in the cache.
void sync_file(const std::string& path) {
  const int fd = ::open(path.c_str(), O_RDONLY);
  if (fd < 0) throw io_error("cannot reopen", path);
  const int rc = ::fsync(fd);
  ::close(fd);
  if (rc != 0) throw io_error("cannot sync", path);
}

}  // namespace

void write_file_atomically(const std::string& path,
                           const std::function<void(std::ostream&)>& write) {
  const std::filesystem::path target(path);
  // The rename would replace whatever is there: a device (/dev/full, as root), a pipe, or a
  // folder's entry the caller never meant to write.
  std::error_code ec;
  const std::filesystem::file_status st = std::filesystem::status(target, ec);
  if (!ec && std::filesystem::exists(st) && !std::filesystem::is_regular_file(st)) {
    throw std::runtime_error("cannot write " + path +
                             ": it exists and is not a regular file (a folder, device or pipe)");
  }
  const std::string tmp = (target.parent_path() /
                           ("." + target.filename().string() + ".tmp" + std::to_string(::getpid())))
                              .string();
  try {
    {
      std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
      if (!out) throw io_error("cannot create", tmp);
      write(out);
      out.flush();
      if (!out) throw io_error("cannot write", tmp);
    }
    sync_file(tmp);
    if (std::rename(tmp.c_str(), path.c_str()) != 0) throw io_error("cannot rename onto", path);
  } catch (...) {
    std::remove(tmp.c_str());
    throw;
  }
}

void write_file_atomically(const std::string& path, std::string_view bytes) {
  write_file_atomically(path, [&](std::ostream& out) {
    out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  });
}

std::string read_file(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw io_error("cannot open", path);
  std::ostringstream buffer;
  buffer << in.rdbuf();
  if (in.bad()) throw io_error("cannot read", path);
  return buffer.str();
}

}  // namespace strata::data
