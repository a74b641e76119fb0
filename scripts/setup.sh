#!/usr/bin/env bash
# Installs the Debian packages rad needs. Idempotent: installs only what is missing and runs
# `apt-get update` only when a package is missing and the package lists are stale or absent.
set -euo pipefail

packages=(
  build-essential cmake pkg-config git
  clang clang-format clang-tidy libclang-rt-14-dev
  libmujoco-dev libmujoco-samples libqhull-dev
  libeigen3-dev liburdfdom-dev libyaml-cpp-dev
  libosmesa6-dev libgl-dev zlib1g-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libcli11-dev nlohmann-json3-dev libfmt-dev libcpp-httplib-dev
  ffmpeg python3 python3-matplotlib chromium pybind11-dev python3-dev python3-numpy
  slurmctld slurmd slurm-client munge iproute2 util-linux
  libroscpp-dev libroscpp-core-dev libsensor-msgs-dev libgeometry-msgs-dev libstd-msgs-dev
  libtf2-msgs-dev ros-core python3-rosbag python3-rospy python3-geometry-msgs python3-sensor-msgs
  python3-tf2-msgs
  libpocketsphinx-dev pocketsphinx-en-us espeak-ng sox
)

missing=()
for p in "${packages[@]}"; do
  if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed"; then
    missing+=("$p")
  fi
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} Debian packages are installed"
  exit 0
fi

if [ "$(id -u)" -ne 0 ]; then
  sudo_cmd=sudo
  command -v sudo >/dev/null || { echo "setup: missing packages (${missing[*]}); run as root" >&2; exit 2; }
else
  sudo_cmd=
fi

echo "setup: installing ${missing[*]}"
export DEBIAN_FRONTEND=noninteractive
# Refresh the lists only when they are older than a day or were never fetched.
lists=/var/lib/apt/lists
if [ -z "$(find "$lists" -maxdepth 1 -name '*Packages*' -mmin -1440 2>/dev/null | head -1)" ]; then
  $sudo_cmd apt-get update -q
fi
$sudo_cmd apt-get install -y -q --no-install-recommends "${missing[@]}"
echo "setup: done"
