#!/usr/bin/env bash
# The unit tests and the tools built with -DOBSCAL_SANITIZE=address,undefined in build-sanitize, and
# run: every finding is fatal. Only what the sanitized run needs is built (no benchmarks, no LCM or
# ROS node tests, which need a network namespace or a roscore and time-sensitive replay), at -O1 to
# keep the build short. Usage: scripts/sanitize.sh [ctest -R regex]
set -euo pipefail
cd "$(dirname "$0")/.."
dir=build-sanitize
cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DOBSCAL_SANITIZE=address,undefined -DOBSCAL_BUILD_BENCHMARKS=OFF > /dev/null
targets=(core_test io_test io_ros_test stm_test models_test observability_test initialization_test simulation_test
         simulation_ros_test calib_test imu_calibrator_test marginalization_test cli_test output_test calibrate_cli_test degeneracy_cli_test
         obscal_calibrate obscal_degeneracy obscal_simulate)
start=$(date +%s)
cmake --build "$dir" -j2 --target "${targets[@]}"
built=$(date +%s)
export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1:detect_stack_use_after_return=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
# Tests of targets not built here (LCM, ROS node, install) are listed by ctest as *_NOT_BUILT.
ctest --test-dir "$dir" --output-on-failure -j2 --timeout 1800 -E '_NOT_BUILT|InstallTest|CMakePackage' \
  ${1:+-R "$1"}
echo "sanitize: build $((built - start)) s, tests $(( $(date +%s) - built )) s"
