#!/usr/bin/env bash
# Takes what a device run (scripts/device-run.sh) brought back: puts its results JSON into
# reports/results/DEVICE/ (complete files only: an incomplete one is refused, resume it first),
# replacing those suites' files and keeping the folder's others (and its README, which says
# each file's revision), and unpacks the talk and shadowing suites' artifacts into out/DEVICE/.
# Usage: scripts/device-results.sh FILES_AT... DEVICE   (e.g. scripts/device-results.sh /work/.device/x h100)
# Several FILES_AT (the calls of one run at one revision, each with its suites) are taken
# together; a suite in a later one replaces the earlier one's.
set -euo pipefail
cd "$(dirname "$0")/.."
[ $# -ge 2 ] || { sed -n '2,8p' "$0"; exit 1; }
device="${*: -1}"
from=$(mktemp -d)
trap 'rm -rf "$from"' EXIT
for d in "${@:1:$#-1}"; do
  [ -f "$d/results.tgz" ] && tar xzf "$d/results.tgz" -C "$from"
  cp "$d"/*.json "$from"/ 2>/dev/null || true
done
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
mkdir -p "reports/results/$device"
cp "${files[@]}" "reports/results/$device/"
rm -rf "out/$device" && mkdir -p "out/$device"
for d in "${@:1:$#-1}"; do  # each call's images, in order
  [ -f "$d/artifacts.tgz" ] && tar xzf "$d/artifacts.tgz" -C "out/$device"
done
ls "reports/results/$device"
