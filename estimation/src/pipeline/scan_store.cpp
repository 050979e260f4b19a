#include "scan_store.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <stdexcept>

namespace strata::estimation::detail {
namespace {

constexpr char kMagic[8] = {'S', 'T', 'R', 'S', 'C', 'A', 'N', '1'};

std::string fresh_scratch_dir() {
  static std::atomic<unsigned> counter{0};
  const auto now = std::chrono::steady_clock::now().time_since_epoch().count();
  const std::filesystem::path p = std::filesystem::temp_directory_path() /
                                  ("strata_scans_" + std::to_string(::getpid()) + "_" +
                                   std::to_string(counter++) + "_" + std::to_string(now % 1000000));
  return p.string();
}

}  // namespace

ScanStore::ScanStore(const std::string& dir)
    : dir_(dir.empty() ? fresh_scratch_dir() : dir), owned_(dir.empty()) {
  std::error_code ec;
  std::filesystem::create_directories(dir_, ec);
  if (ec || !std::filesystem::is_directory(dir_)) {
    throw std::runtime_error("cannot make the scratch folder " + dir_ + ": " + ec.message());
  }
}

ScanStore::~ScanStore() {
  if (!owned_) return;
  std::error_code ec;
  std::filesystem::remove_all(dir_, ec);  // best effort: a leftover temp folder harms nobody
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
