#!/usr/bin/env bash
# Rewrites the committed lavapipe smoke baseline (reports/baselines/lavapipe-smoke.json) that
# scripts/test.sh compares against, at a clean revision: the results name the code they measured.
# Usage: scripts/baseline.sh
set -euo pipefail
cd "$(dirname "$0")/.."
if [ -n "$(git status --porcelain --untracked-files=no)" ]; then
  echo "baseline: the tree has uncommitted changes; commit first" >&2
  exit 1
fi
scripts/build.sh release >/dev/null
# Five repetitions and the instructions of each frame: what the CI check (oitbench history
# check) judges each entry by.
build/release/bin/oitbench bench --suite smoke --benchmark_repetitions=5 --instructions \
  --benchmark_out=reports/baselines/lavapipe-smoke.json --benchmark_out_format=json >/dev/null
echo "baseline: wrote reports/baselines/lavapipe-smoke.json ($(build/release/bin/oitbench --version))"
