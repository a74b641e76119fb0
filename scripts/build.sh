#!/usr/bin/env bash
# Configures and builds rad (Release) into build/; the command-line program is build/bin/rad.
# Extra arguments go to CMake's configure step, e.g. -DRAD_SANITIZE=ON.
# BUILD_DIR overrides the build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
build_dir=${BUILD_DIR:-build}
jobs=${RAD_BUILD_JOBS:-$(nproc)}
cmake -S . -B "$build_dir" -DCMAKE_BUILD_TYPE=${CMAKE_BUILD_TYPE:-Release} "$@" >/dev/null
cmake --build "$build_dir" -j "$jobs"
