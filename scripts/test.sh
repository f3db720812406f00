#!/usr/bin/env bash
# Sets up, builds and runs every test (validation layers on), then the scene-file tests (the
# bad-input corpus) under AddressSanitizer and UBSan. Usage: scripts/test.sh [preset]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/setup.sh
scripts/lint.sh
scripts/fetch-models.sh
scripts/build.sh "$preset"
ctest --preset "$preset"
# Regression check: the smoke suite, five repetitions, against the committed lavapipe baseline:
# image error, drops and memory strictly (compare; its frame time only loosely, relative to the
# run's median ratio); then each entry's work (instructions per frame, where the machine counts
# them; else the process's CPU time) against its own noise: its repetitions' spread, and the
# committed baselines' history where it holds five runs or more (history check).
mkdir -p build
base=reports/baselines/lavapipe-smoke.json
oitbench=build/"$preset"/bin/oitbench
"$oitbench" bench --suite smoke --benchmark_repetitions=5 --instructions \
  --benchmark_out=build/smoke.json \
  --benchmark_out_format=json >/dev/null
"$oitbench" compare "$base" build/smoke.json --time-ratio 4 --time-floor-ms 5 --relative
if [ "$preset" = release ]; then  # the baseline's instructions are a release build's
  rm -f build/history.sqlite
  "$oitbench" history --db build/history.sqlite import-git "$base"
  "$oitbench" history --db build/history.sqlite check "$base" build/smoke.json
fi
cmake --preset asan >/dev/null
cmake --build --preset asan --target oitbench_scene_tests
ctest --preset asan -L scenes
