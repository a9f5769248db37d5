#!/usr/bin/env bash
# Installs what is missing, builds, and calibrates the bundled sample: a simulated planar
# ground-robot recording (ROS 1 bag) with a known extrinsic and time offset. Planar driving cannot
# determine the height of the lever arm, and obscal says so instead of returning a number.
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
cmake -S . -B build -G Ninja -DCMAKE_BUILD_TYPE=Release >/dev/null
cmake --build build -j2 --target obscal_calibrate obscal_sample_data
sample=build/samples/planar

echo
echo "== truth of the sample ($sample/truth.yaml)"
grep -A2 -E '^(extrinsic|timeshift_sensor_body)' "$sample/truth.yaml"
echo
echo "== obscal_calibrate on $sample/simulation.bag"
status=0
./build/bin/obscal_calibrate --bag "$sample/simulation.bag" --local-topic /odom --global-topic /global/pose \
  --output "$sample/result.yaml" --launch "$sample/result.launch" --report "$sample/report.html" \
  > "$sample/summary.txt" || status=$?
sed -n '/^input/,$p' "$sample/summary.txt"
echo
echo "exit code $status (0: every parameter trusted, 3: some parameter untrusted, 2: bad input)"
echo "full result: $sample/result.yaml; launch snippet (publishes only trusted values): $sample/result.launch"
echo "report (open in a browser; self-contained, no script): $sample/report.html"
[ "$status" -eq 0 ] || [ "$status" -eq 3 ]
