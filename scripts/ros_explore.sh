#!/usr/bin/env bash
# The main job over ROS 1: builds strata (with its ROS nodes), then roslaunches
# ros/launch/sim_explore.launch: the simulated Pioneer explores the indoor world through
# strata_sim_node and strata_explore_node. Arguments are roslaunch's (name:=value, see the
# launch file). A master is started by roslaunch when none runs at ROS_MASTER_URI.
set -euo pipefail
root=$(cd "$(dirname "$0")/.." && pwd)
"$root/scripts/build.sh"
if [ ! -x "$root/build/ros_package/strata/strata_explore_node" ]; then
  echo "ros_explore.sh: the ROS nodes were not built (is ROS 1 installed? scripts/install_deps.sh)" >&2
  exit 1
fi
export ROS_PACKAGE_PATH="$root/build/ros_package${ROS_PACKAGE_PATH:+:$ROS_PACKAGE_PATH}"
cd "$root"
exec roslaunch strata sim_explore.launch "$@"
