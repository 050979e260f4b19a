#!/usr/bin/env bash
# Installs the strata build tree into a fresh prefix, then configures, builds and runs the
# consumer project against it. Usage: run_consumer.sh BUILD_DIR WORK_DIR
set -euo pipefail
build=$1
work=$2
here=$(cd "$(dirname "$0")" && pwd)
rm -rf "$work"
mkdir -p "$work"
cmake --install "$build" --prefix "$work/install" >"$work/install.log"
cmake -S "$here" -B "$work/build" -DCMAKE_PREFIX_PATH="$work/install" -DCMAKE_BUILD_TYPE=Release >"$work/configure.log"
cmake --build "$work/build" -j 2 >"$work/build.log"
"$work/build/consumer"
