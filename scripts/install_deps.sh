#!/usr/bin/env bash
# Installs every Debian 12 package strata needs (build, tests, bench) with apt-get, only where missing.
# Does nothing (and needs no root) when all are present. Later issues extend PACKAGES.
set -euo pipefail

PACKAGES=(
  build-essential cmake ccache pkg-config
  libeigen3-dev libpcl-dev libceres-dev libompl-dev
  liburdfdom-dev liburdfdom-headers-dev
  libgtest-dev libgmock-dev libbenchmark-dev liboctomap-dev
  libcli11-dev nlohmann-json3-dev libyaml-cpp-dev libpng-dev zlib1g-dev
  libtinyxml-dev libsdformat-dev libembree-dev libassimp-dev liburdfdom-tools libtbb-dev
  clang-14 libclang-rt-14-dev
  chromium libjs-three
  # ros/ (issue 12): ROS 1 Noetic as Debian 12 packages it (roscpp, rosbag, tf2, messages, master).
  ros-core-dev libtf2-ros-dev libstd-srvs-dev pluginlib-dev python3-roslaunch python3-rosmaster rosout
)

missing=()
for p in "${PACKAGES[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  exit 0
fi

echo "strata: installing missing packages: ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then
  if command -v sudo >/dev/null 2>&1; then SUDO="sudo"; else
    echo "strata: need root (or sudo) to install: ${missing[*]}" >&2; exit 1
  fi
fi
export DEBIAN_FRONTEND=noninteractive
$SUDO apt-get update -qq
$SUDO apt-get install -y --no-install-recommends "${missing[@]}"
