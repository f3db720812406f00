#!/usr/bin/env bash
# Sets up, builds, renders every technique on every scene on the default device (lavapipe on a
# machine without a GPU) and writes a report. Usage: scripts/run.sh [out-dir] [WIDTHxHEIGHT]
set -euo pipefail
cd "$(dirname "$0")/.."
out="${1:-out}"
size="${2:-1024x768}"
scripts/setup.sh
scripts/fetch-models.sh
scripts/build.sh release
exe=build/release/bin/oitbench
mkdir -p "$out/images"
results="$out/results.jsonl"
tmp="$results.tmp"
: >"$tmp"
mapfile -t techniques < <("$exe" list --json | python3 -c 'import json,sys; [print(t["name"]) for t in json.load(sys.stdin)["techniques"]]')
mapfile -t scenes < <("$exe" list --json | python3 -c 'import json,sys; [print(s["name"]) for s in json.load(sys.stdin)["scenes"]]')
total=$(( ${#techniques[@]} * ${#scenes[@]} )); k=0; start=$SECONDS
for scene in "${scenes[@]}"; do
  for technique in "${techniques[@]}"; do
    k=$((k + 1))
    echo "run: [$k/$total] $scene / $technique at $size ($((SECONDS - start)) s elapsed)" >&2
    "$exe" render --scene "$scene" --technique "$technique" --width "${size%x*}" \
      --height "${size#*x}" --json --out "$out/images/$scene-$technique.png" >>"$tmp"
  done
done
mv "$tmp" "$results"   # earlier results stay intact until this run has finished
python3 reports/table.py "$results" --out "$out/report.md"
cat "$out/report.md"
echo "run: report written to $out/report.md, images in $out/images" >&2
