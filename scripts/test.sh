#!/usr/bin/env bash
# Installs what is missing, configures, builds (Release) and runs the whole test suite.
# Works on a fresh machine: everything it needs is installed by scripts/setup.sh.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build -j2
ctest --test-dir build --output-on-failure -j2 --timeout 900
