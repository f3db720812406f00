#!/usr/bin/env bash
# Sets up, builds, runs a suite (default: talk) on the default device (lavapipe on a machine
# without a GPU) and writes the report beside every committed device's results.
# Usage: scripts/run.sh [suite] [out-dir]
set -euo pipefail
cd "$(dirname "$0")/.."
suite="${1:-talk}"
out="${2:-out}"
scripts/setup.sh
scripts/fetch-models.sh
scripts/build.sh release
mkdir -p "$out"
results="$out/$suite.json"
# bench journals each finished entry and writes the results file whole at the end; an
# interrupted run keeps the last complete one (OITBENCH_RESUME=1 continues from the journal).
resume=()
[ "${OITBENCH_RESUME:-0}" = 1 ] && resume=(--resume)
build/release/bin/oitbench bench --suite "$suite" --artifacts "$out/$suite.artifacts" \
  --benchmark_out="$results" --benchmark_out_format=json "${resume[@]}"
committed=()
for f in reports/results/*/*.json; do
  [ -f "$f" ] && committed+=("$f")
done
build/release/bin/oitbench report "$results" "${committed[@]}" --out "$out/report"
echo "run: report written to $out/report/report.html and $out/report/report.md" \
     "(results: $results)" >&2
