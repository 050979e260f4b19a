// strata_sim_node: strata's simulator as a ROS 1 robot (ros/include/strata/ros/contract.hpp).
//   strata_sim_node _world:=world.sdf _robot:=robot.urdf [_start_x:=0 _start_y:=0 _start_yaw:=0
//     _seed:=1 _noise:=true _real_time_factor:=1 _cmd_vel_timeout:=0.5 _scan_mode:=lines|cloud]
// (sim_node_config.hpp); without _robot the URDF is read from robot_description.
// Other nodes run with /use_sim_time true: this node publishes /clock.

#include <ros/ros.h>

#include <algorithm>
#include <cstdio>
#include <exception>
#include <string>

#include "sim_node.hpp"
#include "sim_node_config.hpp"

namespace {

// ROS_FATAL gets one line: multi-line messages (sdformat's) are joined.
std::string one_line(std::string text) {
  std::replace(text.begin(), text.end(), '\n', ' ');
  return text;
}

}  // namespace

int main(int argc, char** argv) {
  std::setvbuf(stdout, nullptr, _IOLBF, 0);  // lines reach roslaunch's screen as written
  // Without a master, ros::init (it sets the _param:= arguments) and every parameter lookup
  // would wait for one forever: bounded while starting, unbounded again once it answered.
  ros::master::setRetryTimeout(ros::WallDuration(3.0));
  ros::init(argc, argv, "strata_sim_node");
  if (!ros::master::check()) {
    ROS_FATAL("strata_sim_node: no ROS master at %s", ros::master::getURI().c_str());
    return 1;
  }
  ros::master::setRetryTimeout(ros::WallDuration(0.0));
  // Outside the try: the last NodeHandle's destructor shuts ROS down, logging included, and the
  // fatal line is logged after the try's locals are gone.
  ros::NodeHandle nh, pnh("~");
  try {
    strata_sim_node::SimNode node(strata_sim_node::read_sim_node_config(nh, pnh), nh, pnh);
    node.run();
  } catch (const std::exception& e) {
    ROS_FATAL("strata_sim_node: %s", one_line(e.what()).c_str());
    return 1;
  }
  return 0;
}
