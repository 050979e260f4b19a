#include "scan_store.hpp"

#include <fcntl.h>
#include <sys/file.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace strata::estimation::detail {
namespace {

constexpr char kMagic[8] = {'S', 'T', 'R', 'S', 'C', 'A', 'N', '1'};

constexpr char kPrefix[] = "strata_scans_";
constexpr char kLock[] = ".lock";

std::string fresh_name() {
  static std::atomic<unsigned> counter{0};
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  return std::to_string(::getpid()) + "_" + std::to_string(counter++) + "_" +
         std::to_string(now % 1000000);
}

// Removes the scratch folders under `tmp` whose lock nobody holds: their run died without
// removing them (a killed run left 3-5 MB a scan; the test suite's SIGKILL trials left dozens).
// The lock, not the process id, says whether a run lives: ids are reused, and a run in another
// PID namespace sharing the folder has an id that means nothing here.
void remove_dead_folders(const std::filesystem::path& tmp) {
  std::error_code ec;
  for (std::filesystem::directory_iterator it(tmp, ec), end; !ec && it != end; it.increment(ec)) {
    const std::string name = it->path().filename().string();
    if (name.rfind(kPrefix, 0) != 0 || !it->is_directory(ec)) continue;
    const int fd = ::open((it->path() / kLock).c_str(), O_RDONLY | O_CLOEXEC);
    if (fd < 0) continue;  // not a locked store (or not readable): left alone
    if (::flock(fd, LOCK_EX | LOCK_NB) == 0) {
      std::error_code rm;
      std::filesystem::remove_all(it->path(), rm);
    }
    ::close(fd);
  }
}

}  // namespace

ScanStore::ScanStore(const std::string& dir) : dir_(dir), owned_(dir.empty()) {
  std::error_code ec;
  if (!owned_) {
    std::filesystem::create_directories(dir_, ec);
    if (ec || !std::filesystem::is_directory(dir_)) {
      throw std::runtime_error("cannot make the scratch folder " + dir_ + ": " + ec.message());
    }
    return;
  }
  const std::filesystem::path tmp = std::filesystem::temp_directory_path(ec);
  if (ec) throw std::runtime_error("no temporary directory for the scratch scans: " + ec.message());
  remove_dead_folders(tmp);
  // Made under a name the sweep does not match and locked before it gets its own, so that no
  // other run's sweep sees it unlocked.
  const std::string name = fresh_name();
  const std::filesystem::path making = tmp / ("." + std::string(kPrefix) + name);
  dir_ = (tmp / (kPrefix + name)).string();
  std::filesystem::create_directories(making, ec);
  if (!ec) {
    lock_fd_ = ::open((making / kLock).c_str(), O_RDWR | O_CREAT | O_CLOEXEC, 0644);
    if (lock_fd_ < 0 || ::flock(lock_fd_, LOCK_EX | LOCK_NB) != 0) {
      ec = std::error_code(errno, std::generic_category());
    } else {
      std::filesystem::rename(making, dir_, ec);
    }
  }
  if (ec) {
    std::error_code ignored;
    std::filesystem::remove_all(making, ignored);
    if (lock_fd_ >= 0) ::close(lock_fd_);
    throw std::runtime_error("cannot make the scratch folder " + dir_ + ": " + ec.message());
  }
}

ScanStore::~ScanStore() {
  if (!owned_) return;
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);  // best effort: the next run removes what is left
  if (lock_fd_ >= 0) ::close(lock_fd_);
}

std::string ScanStore::path(std::size_t index) const {
  char name[32];
  std::snprintf(name, sizeof name, "%06zu.scan", index);
  return (std::filesystem::path(dir_) / name).string();
}

void ScanStore::put(std::size_t index, const std::vector<Eigen::Vector3f>& points) const {
  const std::string p = path(index);
  std::ofstream out(p, std::ios::binary | std::ios::trunc);
  const std::uint64_t n = points.size();
  out.write(kMagic, sizeof kMagic);
  out.write(reinterpret_cast<const char*>(&n), sizeof n);
  for (const Eigen::Vector3f& q : points)
    out.write(reinterpret_cast<const char*>(q.data()), 3 * sizeof(float));
  out.flush();
  if (!out) throw std::runtime_error("cannot write the scratch scan " + p);
}

std::vector<Eigen::Vector3f> ScanStore::get(std::size_t index) const {
  const std::string p = path(index);
  std::ifstream in(p, std::ios::binary);
  char magic[8];
  std::uint64_t n = 0;
  in.read(magic, sizeof magic);
  in.read(reinterpret_cast<char*>(&n), sizeof n);
  if (!in || std::memcmp(magic, kMagic, sizeof magic) != 0 || n > (std::uint64_t{1} << 32)) {
    throw std::runtime_error("scratch scan " + p + " is missing or damaged");
  }
  std::vector<Eigen::Vector3f> points(n);
  for (Eigen::Vector3f& q : points) in.read(reinterpret_cast<char*>(q.data()), 3 * sizeof(float));
  if (!in) throw std::runtime_error("scratch scan " + p + " is truncated");
  return points;
}

}  // namespace strata::estimation::detail
