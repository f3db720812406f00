#!/usr/bin/env bash
# Sets up, builds and runs every test (validation layers on), then the scene-file tests (the
# bad-input corpus) under AddressSanitizer and UBSan. Usage: scripts/test.sh [preset]
set -euo pipefail
cd "$(dirname "$0")/.."
preset="${1:-release}"
scripts/setup.sh
scripts/fetch-models.sh
scripts/build.sh "$preset"
ctest --preset "$preset"
cmake --preset asan >/dev/null
cmake --build --preset asan --target oitbench_scene_tests
ctest --preset asan -L scenes
