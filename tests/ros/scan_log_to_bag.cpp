// scan_log_to_bag LOG OUT.bag: a scan log as a bag (/cloud, /odom, /tf, /tf_static), for the
// build-map --rosbag command-line test.

#include <cstdio>
#include <exception>
#include <strata/data/scan_log.hpp>

#include "ros/bag_writer.hpp"

int main(int argc, char** argv) {
  if (argc != 3) {
    std::fprintf(stderr, "usage: scan_log_to_bag LOG_DIR OUT.bag\n");
    return 2;
  }
  try {
    strata::test::write_cloud_bag(strata::data::read_scan_log(argv[1]), argv[2]);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "scan_log_to_bag: %s\n", e.what());
    return 1;
  }
  return 0;
}
