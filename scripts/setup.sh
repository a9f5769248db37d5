#!/usr/bin/env bash
# Installs every Debian package obscal needs to build, test and run.
# Idempotent and quick when everything is present: apt is only called for missing packages.
set -euo pipefail

packages=(
  build-essential cmake ninja-build pkg-config
  libeigen3-dev libceres-dev libopencv-dev
  libgtest-dev libgmock-dev libbenchmark-dev
  libyaml-cpp-dev libcli11-dev libgeographiclib-dev nlohmann-json3-dev
  liblcm-dev liblcm-bin libglib2.0-dev
  ros-core-dev librosbag-dev libtf2-ros-dev libtf2-eigen-dev
  libnav-msgs-dev libgeometry-msgs-dev libsensor-msgs-dev libtf2-msgs-dev libdiagnostic-msgs-dev
  libstd-msgs-dev libtopic-tools-dev
  python3-catkin-pkg python3-yaml iproute2 util-linux libbz2-dev
  clang libclang-rt-14-dev
  chromium
  libapriltag-dev
)

missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done

if [ ${#missing[@]} -eq 0 ]; then
  echo "setup: all ${#packages[@]} packages present"
  exit 0
fi

echo "setup: installing ${#missing[@]} package(s): ${missing[*]}"
sudo=""
[ "$(id -u)" -eq 0 ] || sudo="sudo"
export DEBIAN_FRONTEND=noninteractive
$sudo apt-get update -qq
$sudo apt-get install -y -qq --no-install-recommends "${missing[@]}"
