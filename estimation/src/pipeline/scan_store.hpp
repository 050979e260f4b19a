#pragma once
// Internal: the scans of a mapping run, kept on disk so that a log of thousands fits in memory.

#include <Eigen/Core>
#include <cstddef>
#include <string>
#include <vector>

namespace strata::estimation::detail {

/// One file per scan (raw float32 x y z in the sensor frame) in a scratch folder. Scratch: not
/// synced, nothing depends on it surviving a crash.
class ScanStore {
 public:
  /// `dir` empty: a fresh folder under the temporary directory, removed by the destructor and
  /// held by a lock on its `.lock` file while the store lives; the folders of runs that died
  /// without removing theirs (SIGKILL, a crash) are removed first: those whose lock is free.
  /// @throws std::runtime_error when the folder cannot be made.
  explicit ScanStore(const std::string& dir);
  ~ScanStore();
  ScanStore(const ScanStore&) = delete;
  ScanStore& operator=(const ScanStore&) = delete;

  /// @throws std::runtime_error naming the file when it cannot be written.
  void put(std::size_t index, const std::vector<Eigen::Vector3f>& points) const;
  /// @throws std::runtime_error naming the file when it is missing or damaged.
  std::vector<Eigen::Vector3f> get(std::size_t index) const;
  const std::string& dir() const { return dir_; }

 private:
  std::string path(std::size_t index) const;
  std::string dir_;
  bool owned_ = false;
  int lock_fd_ = -1;  // holds the owned folder's lock until the destructor
};

}  // namespace strata::estimation::detail
