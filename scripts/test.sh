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
# Regression check: the smoke suite against the committed lavapipe baseline; time loosely and
# relative to the run's median ratio (CI machines are noisy, and slower or faster as a whole),
# image error, drops and memory strictly.
mkdir -p build
build/"$preset"/bin/oitbench bench --suite smoke --benchmark_out=build/smoke.json \
  --benchmark_out_format=json >/dev/null
build/"$preset"/bin/oitbench compare reports/baselines/lavapipe-smoke.json build/smoke.json \
  --time-ratio 4 --time-floor-ms 5 --relative
cmake --preset asan >/dev/null
cmake --build --preset asan --target oitbench_scene_tests
ctest --preset asan -L scenes
