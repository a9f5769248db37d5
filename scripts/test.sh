#!/usr/bin/env bash
# Installs what is missing, configures, builds (Release) and runs the whole test suite; then builds
# the unit tests and the tools with AddressSanitizer and UndefinedBehaviorSanitizer and runs them
# (build-sanitize), and runs every libFuzzer target briefly (build-fuzz, scripts/fuzz.sh).
# Works on a fresh machine: everything it needs is installed by scripts/setup.sh.
# OBSCAL_SKIP_SANITIZE=1 / OBSCAL_SKIP_FUZZ=1 skip the last two stages.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 900

if [ "${OBSCAL_SKIP_SANITIZE:-0}" != 1 ]; then
  bash scripts/sanitize.sh
fi
if [ "${OBSCAL_SKIP_FUZZ:-0}" != 1 ]; then
  bash scripts/fuzz.sh --seconds "${OBSCAL_FUZZ_SECONDS:-20}"
fi
