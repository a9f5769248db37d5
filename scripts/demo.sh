#!/usr/bin/env bash
# Installs what is missing, builds, and runs the project's main demonstration on bundled data.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target obscal_demo
./build/bin/obscal_demo "$@"
