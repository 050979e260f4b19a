#include "indexed_source.hpp"

#include <algorithm>
#include <cassert>
#include <stdexcept>
#include <strata/data/atomic_file.hpp>
#include <system_error>
#include <utility>

#include "text_lines.hpp"

namespace strata::data::detail {

namespace fs = std::filesystem;

IndexedSource::IndexedSource(SourceInfo info, std::vector<IndexedScan> scans,
                             PointReader read_points, std::vector<IndexedScan> lines)
    : info_(std::move(info)),
      scans_(std::move(scans)),
      lines_(std::move(lines)),
      read_points_(std::move(read_points)) {
  assert(!scans_.empty() && read_points_);
  info_.has_ground_truth = std::all_of(scans_.begin(), scans_.end(), [](const IndexedScan& s) {
    return s.T_world_base_true.has_value();
  });
}

const IndexedScan& IndexedSource::at(const std::vector<IndexedScan>& entries, std::size_t i,
                                     const char* function, const char* noun) {
  if (i >= entries.size()) {
    throw std::out_of_range(std::string(function) + ": " + noun + " " + std::to_string(i) +
                            " of a source with " + std::to_string(entries.size()));
  }
  return entries[i];
}

std::string IndexedSource::name(std::size_t i) const {
  return at(scans_, i, "ScanSource::name", "scan").path.filename().string();
}

SourceScan IndexedSource::read(std::size_t i) const {
  return read_entry(at(scans_, i, "ScanSource::read", "scan"), i);
}

SourceScan IndexedSource::read_line(std::size_t k) const {
  SourceScan out = read_entry(at(lines_, k, "ScanSource::read_line", "line"), k);
  out.name = "lines/" + out.name;
  return out;
}

SourceScan IndexedSource::read_entry(const IndexedScan& s, std::size_t i) const {
  const std::string path = s.path.string();
  std::error_code ec;
  if (!fs::is_regular_file(s.path, ec)) {
    throw ParseError::in_file(path, fs::exists(s.path, ec) ? "not a file" : "missing scan");
  }
  SourceScan out;
  try {
    out.scan.points = read_points_(path);
  } catch (const ParseError&) {
    throw;
  } catch (const std::runtime_error& e) {
    throw ParseError(e.what());  // I/O errors ("cannot open <path>: ...") name the file already
  }
  out.index = i;
  out.name = s.path.filename().string();
  out.scan.stamp = s.stamp;
  out.scan.T_world_sensor = s.T_odom_base * s.T_base_sensor;
  out.T_odom_base = s.T_odom_base;
  out.T_base_sensor = s.T_base_sensor;
  out.T_world_base_true = s.T_world_base_true;
  return out;
}

std::vector<fs::path> list_files(const fs::path& dir, const std::string& ext) {
  std::error_code ec;
  if (!fs::is_directory(dir, ec)) throw ParseError::in_file(dir.string(), "no such folder");
  fs::directory_iterator it(dir, ec);
  if (ec) throw ParseError::in_file(dir.string(), "cannot read folder: " + ec.message());
  std::vector<fs::path> files;
  for (const fs::directory_entry& e : it) {
    const std::string name = e.path().filename().string();
    if (name.size() > ext.size() && name.compare(name.size() - ext.size(), ext.size(), ext) == 0 &&
        e.is_regular_file(ec)) {
      files.push_back(e.path());
    }
  }
  std::sort(files.begin(), files.end(),
            [](const fs::path& a, const fs::path& b) { return a.filename() < b.filename(); });
  return files;
}

ParseError pose_count_error(const std::string& file, std::size_t have, std::size_t needed,
                            const std::string& context, const std::string& noun) {
  const std::vector<std::size_t> lines = record_lines(read_file(file));
  const std::string suffix = context.empty() ? "" : " (" + context + ")";
  if (have < needed) {
    const std::string reason = "ends after " + std::to_string(have) + " " + noun + ", but " +
                               std::to_string(needed) + " are needed" + suffix;
    if (lines.empty()) return ParseError::in_file(file, reason);
    return ParseError::at_line(file, lines.back(), reason);
  }
  const std::string reason = std::to_string(have) + " " + noun + " for " + std::to_string(needed) +
                             " scans: this is one too many" + suffix;
  if (needed >= lines.size()) return ParseError::in_file(file, reason);
  return ParseError::at_line(file, lines[needed], reason);
}

void require_file(const fs::path& path, const std::string& reason) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) throw ParseError::in_file(path.string(), reason);
}

void throw_if_invalid(const std::string& error, const char* function) {
  if (!error.empty()) throw std::invalid_argument(std::string(function) + ": " + error);
}

}  // namespace strata::data::detail
