#!/usr/bin/env bash
# Builds the libFuzzer targets (test/fuzz; clang with AddressSanitizer and UndefinedBehaviorSanitizer)
# in build-fuzz and runs each for a given time from its seed corpus (test/fuzz/corpus/<target>).
# New corpus entries go to build-fuzz/corpus/<target>, findings to build-fuzz/artifacts/ (each
# should become a regression test). Exit status 1 if any target found a crash, leak or timeout.
# Usage: scripts/fuzz.sh [--seconds N (default 60)] [--build-only] [target ...]
set -euo pipefail
cd "$(dirname "$0")/.."
seconds=60
build_only=0
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    --build-only) build_only=1; shift ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(fuzz_tum fuzz_euroc fuzz_hand_eye fuzz_positions fuzz_imu fuzz_kalibr_imu_config fuzz_kalibr_target_config
     fuzz_kalibr_camchain fuzz_yaml_config fuzz_bag fuzz_lcm_decode)
[ ${#targets[@]} -gt 0 ] || targets=("${all[@]}")
dir=build-fuzz
CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_CXX_FLAGS_RELEASE="-O1 -DNDEBUG" \
  -DOBSCAL_BUILD_FUZZERS=ON -DOBSCAL_SANITIZE=address,undefined -DOBSCAL_BUILD_TESTS=OFF -DOBSCAL_BUILD_BENCHMARKS=OFF > /dev/null
cmake --build "$dir" -j2 --target "${targets[@]}"
[ "$build_only" = 1 ] && exit 0

export ASAN_OPTIONS=detect_leaks=1:abort_on_error=1
export UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1
mkdir -p "$dir/artifacts"
failed=0
for t in "${targets[@]}"; do
  corpus=$dir/corpus/$t
  mkdir -p "$corpus"
  log=$dir/$t.log
  status=0
  "$dir/bin/$t" "$corpus" "test/fuzz/corpus/$t" -max_total_time="$seconds" -rss_limit_mb=4096 -timeout=60 \
    -seed="${OBSCAL_FUZZ_SEED:-11}" \
    -artifact_prefix="$dir/artifacts/$t-" -print_final_stats=1 > "$log" 2>&1 || status=$?
  runs=$(grep -o 'stat::number_of_executed_units: *[0-9]*' "$log" | grep -o '[0-9]*$' || echo "?")
  coverage=$(grep -o 'cov: [0-9]*' "$log" | tail -1 || true)
  if [ "$status" -ne 0 ]; then
    failed=1
    echo "fuzz: $t FAILED after $runs runs (exit $status); see $log and $dir/artifacts/"
    grep -m5 -E 'ERROR|SUMMARY|deadly signal|==[0-9]+==' "$log" || true
  else
    echo "fuzz: $t: $runs runs in ${seconds} s, $coverage, no finding"
  fi
done
exit $failed
