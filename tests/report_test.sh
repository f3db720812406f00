#!/usr/bin/env bash
# oitbench report end to end: a real bench run with --artifacts beside the checked-in fixtures,
# the report written, its gallery and charts present, and report.html opened in headless
# Chromium with no console message and no network request. Usage: report_test.sh OITBENCH SRC
set -euo pipefail
exe="$1"
src="$2"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$exe" bench --suite smoke --benchmark_filter='^quads/' --artifacts "$work/quads.artifacts" \
  --benchmark_out="$work/quads.json" --benchmark_out_format=json >/dev/null 2>"$work/log" ||
  { cat "$work/log"; exit 1; }
# The interpreter `oitbench report` runs: scripts/setup.sh's build/venv (with FLIP), which the
# tests then require.
python=/usr/bin/python3
if [ -x "$src/build/venv/bin/python3" ]; then
  python="$src/build/venv/bin/python3"
  export OITBENCH_REQUIRE_FLIP=1
fi
"$python" -m unittest discover -s "$src/reports/tests" 2>"$work/log" || { cat "$work/log"; exit 1; }
"$exe" report "$work/quads.json" "$src"/reports/tests/fixtures/*.json --out "$work/report"
flipped=()
[ "${OITBENCH_REQUIRE_FLIP:-0}" = 1 ] && flipped=(gallery/quads-linked_list-160x120.flip.png)
for f in report.md report.html charts/layers-quads.png charts/layers-quads.svg \
         gallery/quads-160x120.reference.png gallery/quads-linked_list-160x120.diff.png \
         "${flipped[@]}"; do
  [ -s "$work/report/$f" ] || { echo "FAIL: report lacks $f"; ls -R "$work/report"; exit 1; }
done
grep -q "^| Linked List | 743 fps (x1.00) |" "$work/report/report.md" ||
  { echo "FAIL: no talk table in report.md"; exit 1; }
# Bad input: a clear error and a non-zero exit.
echo '{"context": {}}' >"$work/bad.json"
if "$exe" report "$work/bad.json" --out "$work/bad" 2>"$work/log"; then
  echo "FAIL: report accepted a file without benchmarks"; exit 1
fi
grep -q "no 'benchmarks' list" "$work/log" || { cat "$work/log"; exit 1; }
mkdir -p "${OITBENCH_TEST_OUT:-$work}"
/usr/bin/python3 "$src/reports/tests/html_check.py" "$work/report/report.html" \
  "${OITBENCH_TEST_OUT:-$work}/report-screenshot.png"
