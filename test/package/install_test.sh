#!/usr/bin/env bash
# Installs the build into a temporary prefix and runs every tool from there, as a user of
# `cmake --install` would: --help of all five tools, the libraries resolved inside the prefix (not
# the build tree), the data files present, and the demo calibration of a simulated planar recording
# (exit 3: the lever arm's height is unobservable).   Usage: install_test.sh BUILD_DIR
set -euo pipefail
build=$1
work=$(mktemp -d "${TMPDIR:-/tmp}/obscal_install_test.XXXXXX")
trap 'rm -rf "$work"' EXIT
prefix=$work/prefix
cmake --install "$build" --prefix "$prefix" > "$work/install.log"
fail() { echo "install test: $*" >&2; exit 1; }

tools="obscal_calibrate obscal_degeneracy obscal_simulate obscal_lcm_live obscal_ros_node"
for tool in $tools; do
  exe=$prefix/bin/$tool
  [ -x "$exe" ] || fail "$tool is not installed in $prefix/bin"
  # Every obscal library must come from the prefix: the build tree must not be needed.
  if ldd "$exe" | grep -E 'libobscal|not found' | grep -v "=> $prefix/" ; then
    fail "$tool resolves libraries outside $prefix (above)"
  fi
  readelf -d "$exe" | grep -q 'RUNPATH.*\$ORIGIN' || fail "$tool has no \$ORIGIN-relative RUNPATH"
  if readelf -d "$exe" | grep RUNPATH | grep -q "$build"; then fail "$tool's RUNPATH names the build tree"; fi
  "$exe" --help > "$work/$tool.help" || fail "$tool --help exited $?"
  grep -q "$tool" "$work/$tool.help" || fail "$tool --help does not name the tool"
done
[ -x "$prefix/lib/obscal/obscal_ros_node" ] || fail "the ROS node is not in lib/obscal (roslaunch's place)"
"$prefix/lib/obscal/obscal_ros_node" --help > /dev/null || fail "lib/obscal/obscal_ros_node --help failed"
for f in share/obscal/launch share/obscal/package.xml share/obscal/lcm/calibration_status_t.lcm \
         include/obscal_lcm/calibration_status_t.hpp share/doc/obscal/README.md share/doc/obscal/calibrate.md; do
  [ -e "$prefix/$f" ] || fail "$f is not installed"
done
ls "$prefix"/share/obscal/launch/*.launch > /dev/null || fail "no launch files installed"

# The demo: the bundled sample's recording, calibrated with the installed tools.
"$prefix/bin/obscal_simulate" --motion planar --duration 60 --seed 7 \
  --extrinsic "0.25 -0.1 0.4 0 0 0.3826834 0.9238795" --time-offset 0.035 -o "$work/sample" --write-bag --write-truth > /dev/null
status=0
"$prefix/bin/obscal_calibrate" --bag "$work/sample/simulation.bag" --local-topic /odom --global-topic /global/pose \
  -o "$work/result.yaml" --launch "$work/result.launch" > "$work/summary.txt" || status=$?
[ "$status" -eq 3 ] || { cat "$work/summary.txt"; fail "the demo calibration exited $status, expected 3"; }
grep -q 'timeshift_sensor_body: 0.03' "$work/result.yaml" || fail "the demo's time offset is not about 35 ms"
grep -q 'UNTRUSTED' "$work/summary.txt" || fail "the demo names no untrusted parameter"
echo "install test: 5 tools run from $prefix; demo exit 3 as expected"
