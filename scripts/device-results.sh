#!/usr/bin/env bash
# Takes what a device run (scripts/device-run.sh) brought back: replaces
# reports/results/DEVICE/ entirely with its results JSON (complete files only: an incomplete
# one is refused, resume it first) and unpacks the talk suite's artifacts into out/DEVICE/.
# Usage: scripts/device-results.sh FILES_AT DEVICE   (e.g. scripts/device-results.sh /work/.device/x h100)
set -euo pipefail
cd "$(dirname "$0")/.."
from="$1"; device="$2"
shopt -s nullglob
files=("$from"/*.json)
[ ${#files[@]} -gt 0 ] || { echo "device-results: no results JSON in $from" >&2; exit 1; }
for f in "${files[@]}"; do
  python3 - "$f" <<'PY' || { echo "device-results: $f is incomplete or not results; resume the run" >&2; exit 1; }
import json, sys
j = json.load(open(sys.argv[1]))
assert "benchmarks" in j and j["context"].get("oitbench_complete") != "false"
PY
done
rm -rf "reports/results/$device" && mkdir -p "reports/results/$device"
cp "${files[@]}" "reports/results/$device/"
if [ -f "$from/artifacts.tgz" ]; then
  rm -rf "out/$device" && mkdir -p "out/$device"
  tar xzf "$from/artifacts.tgz" -C "out/$device"
fi
ls "reports/results/$device"
