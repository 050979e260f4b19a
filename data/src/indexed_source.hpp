#pragma once
// Internal: the one ScanSource implementation behind every format. A format's opener lists its
// scan files with their poses (the index) and names the function that reads one file's points;
// this class does the rest (bounds, missing files, error wrapping, composing the poses).

#include <Eigen/Core>
#include <filesystem>
#include <functional>
#include <optional>
#include <strata/data/parse_error.hpp>
#include <strata/data/scan_source.hpp>
#include <string>
#include <vector>

namespace strata::data::detail {

/// Everything about one scan except its points.
struct IndexedScan {
  std::filesystem::path path;
  double stamp = 0.0;  ///< [s]
  Eigen::Isometry3d T_odom_base = Eigen::Isometry3d::Identity();
  Eigen::Isometry3d T_base_sensor = Eigen::Isometry3d::Identity();
  std::optional<Eigen::Isometry3d> T_world_base_true;
};

/// Reads the points (sensor frame, metres) of one scan file; throws ParseError naming it.
using PointReader = std::function<std::vector<Eigen::Vector3f>(const std::string& path)>;

class IndexedSource final : public ScanSource {
 public:
  /// `scans` must not be empty; `info.has_ground_truth` is set from them.
  IndexedSource(SourceInfo info, std::vector<IndexedScan> scans, PointReader read_points,
                std::vector<IndexedScan> lines = {});

  std::size_t size() const override { return scans_.size(); }
  const SourceInfo& info() const override { return info_; }
  std::string name(std::size_t i) const override;
  SourceScan read(std::size_t i) const override;
  std::size_t line_count() const override { return lines_.size(); }
  SourceScan read_line(std::size_t k) const override;

 private:
  // entries[i], or std::out_of_range naming `function` and the `noun` ("scan", "line").
  static const IndexedScan& at(const std::vector<IndexedScan>& entries, std::size_t i,
                               const char* function, const char* noun);
  SourceScan read_entry(const IndexedScan& s, std::size_t i) const;

  SourceInfo info_;
  std::vector<IndexedScan> scans_;
  std::vector<IndexedScan> lines_;
  PointReader read_points_;
};

/// The regular files directly in `dir` whose name ends in `ext` (".pcd"), sorted by name.
/// @throws ParseError naming `dir` when it is not a readable folder.
std::vector<std::filesystem::path> list_files(const std::filesystem::path& dir,
                                              const std::string& ext);

/// The error for a file of one record a line that holds `have` records (`noun`: "poses") where
/// `needed` are needed. Names the line where it ends (too few) or the first record too many;
/// `context` is appended in parentheses.
ParseError pose_count_error(const std::string& file, std::size_t have, std::size_t needed,
                            const std::string& context, const std::string& noun = "poses");

/// @throws ParseError "<path>: <reason>" when `path` is not a regular file.
void require_file(const std::filesystem::path& path, const std::string& reason);

/// Throws std::invalid_argument "<function>: <reason>" when `error` is not empty.
void throw_if_invalid(const std::string& error, const char* function);

}  // namespace strata::data::detail
