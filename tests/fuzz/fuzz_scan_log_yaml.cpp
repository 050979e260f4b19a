// read_scan_log on a log folder whose sensor.yaml is the input; the folder's odometry.tum and
// its one scan are fixed and valid.

#include <strata/data/parse_error.hpp>
#include <strata/data/scan_log.hpp>

#include "fuzz_input.hpp"

namespace {

const std::filesystem::path& log_dir() {
  static const std::filesystem::path dir = [] {
    const std::filesystem::path d = strata::fuzz::scratch_dir("scan_log_yaml") / "log";
    std::filesystem::create_directories(d / "scans");
    const std::string tum = "0.5 1 2 0 0 0 0 1\n";
    const std::string pcd =
        "VERSION 0.7\nFIELDS x y z\nSIZE 4 4 4\nTYPE F F F\nCOUNT 1 1 1\nWIDTH 2\nHEIGHT 1\n"
        "POINTS 2\nDATA ascii\n1 2 3\n4 5 6\n";
    strata::fuzz::write_bytes(d / "odometry.tum", reinterpret_cast<const std::uint8_t*>(tum.data()),
                              tum.size());
    strata::fuzz::write_bytes(d / "scans" / "000000.pcd",
                              reinterpret_cast<const std::uint8_t*>(pcd.data()), pcd.size());
    return d;
  }();
  return dir;
}

}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::filesystem::path& dir = log_dir();
  strata::fuzz::write_bytes(dir / "sensor.yaml", data, size);
  try {
    const strata::data::ScanLog log = strata::data::read_scan_log(dir.string());
    for (std::size_t i = 0; i < log.scans.size(); ++i) log.T_base_sensor(i);
  } catch (const strata::data::ParseError&) {
  }
  return 0;
}
