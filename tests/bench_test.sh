#!/usr/bin/env bash
# oitbench bench and compare: Google Benchmark JSON that compare.py reads, honest runs that pass,
# doctored results (error rose, time x10) that fail, and bad suites that exit non-zero.
set -euo pipefail
exe="$1"
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
run() { "$exe" bench --suite smoke --benchmark_filter='^quads/.*/160x120/' --benchmark_out="$1" \
          --benchmark_out_format=json >/dev/null 2>"$work/log" || { cat "$work/log"; exit 1; }; }
run "$work/a.json"
run "$work/b.json"

python3 - "$work/a.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
for key in ("oitbench_device", "oitbench_driver", "oitbench_vulkan", "oitbench_build_type", "oitbench_revision"):
    assert key in j["context"], key
need = {"gpu_ms", "fps", "cpu_ms", "bytes", "bytes_per_fragment", "fragments", "stored", "dropped",
        "passes", "triangles", "max_depth_complexity", "rmse", "psnr", "max_error", "frac_over_2_255"}
assert len(j["benchmarks"]) >= 6
for b in j["benchmarks"]:
    if b.get("error_occurred"):  # a feature the device lacks is data, said as such
        assert b["error_message"].startswith("not supported"), (b["name"], b["error_message"])
        continue
    missing = need - b.keys()
    assert not missing, (b["name"], missing)
    assert any(k.startswith("pass_") for k in b), b["name"]
PY
/usr/bin/python3 /usr/share/benchmark/compare.py benchmarks "$work/a.json" "$work/b.json" >/dev/null

# Two honest runs of a 2-core machine under ctest -j2 differ by up to ~3x on entries of a few ms;
# the doctored one below is 10x + 10 ms.
"$exe" compare "$work/a.json" "$work/b.json" --time-ratio 6 --time-floor-ms 5 >/dev/null ||
  { echo "FAIL: two honest runs did not compare clean"; "$exe" compare "$work/a.json" "$work/b.json" --time-ratio 6 --time-floor-ms 5; exit 1; }
python3 - "$work/a.json" "$work/error.json" "$work/time.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
e = json.loads(json.dumps(j)); t = json.loads(json.dumps(j))
e["benchmarks"][1]["rmse"] += 0.02
for b in t["benchmarks"]: b["real_time"] = b["real_time"] * 10 + 10  # past ratio and floor
json.dump(e, open(sys.argv[2], "w")); json.dump(t, open(sys.argv[3], "w"))
PY
for doctored in error time; do
  if "$exe" compare "$work/a.json" "$work/$doctored.json" --time-ratio 6 --time-floor-ms 5 >/dev/null; then
    echo "FAIL: compare passed a result whose $doctored got worse"; exit 1
  fi
done
# --relative judges against the run's median ratio: a machine 10x slower as a whole passes, one
# entry 10x (+10 ms) slower than the rest does not.
python3 - "$work/a.json" "$work/slow.json" "$work/one.json" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
s = json.loads(json.dumps(j)); o = json.loads(json.dumps(j))
for b in s["benchmarks"]: b["real_time"] *= 10
name = next(b["name"] for b in j["benchmarks"] if not b.get("error_occurred") and b["real_time"] > 0)
for b in o["benchmarks"]:
    if b["name"] == name: b["real_time"] = b["real_time"] * 10 + 10
json.dump(s, open(sys.argv[2], "w")); json.dump(o, open(sys.argv[3], "w"))
PY
"$exe" compare "$work/a.json" "$work/slow.json" --time-ratio 6 --time-floor-ms 5 --relative \
  >/dev/null || { echo "FAIL: --relative flagged a machine slower as a whole"; exit 1; }
if "$exe" compare "$work/a.json" "$work/one.json" --time-ratio 6 --time-floor-ms 5 --relative \
  >/dev/null; then echo "FAIL: --relative passed one entry 10x slower"; exit 1; fi
if "$exe" bench --suite no-such-suite >/dev/null 2>"$work/err"; then echo "FAIL: unknown suite ran"; exit 1; fi
grep -q "unknown suite 'no-such-suite'" "$work/err" || { cat "$work/err"; exit 1; }
echo '{"groups": [{"scenes": ["quads"], "techniques": ["magic"], "extents": ["64x64"]}]}' >"$work/bad.json"
if "$exe" bench --suite "$work/bad.json" >/dev/null 2>"$work/err"; then echo "FAIL: bad suite ran"; exit 1; fi
grep -q "unknown technique 'magic'" "$work/err" || { cat "$work/err"; exit 1; }
echo '{"groups": [{"scenes": ["quads"], "techniques": ["freepipe"], "extents": ["64x64"], "knobs": [{"k": 2.5}]}]}' >"$work/frac.json"
if "$exe" bench --suite "$work/frac.json" >/dev/null 2>"$work/err"; then echo "FAIL: a fractional knob ran"; exit 1; fi
grep -q "knob k=2.5 is not an integer" "$work/err" || { cat "$work/err"; exit 1; }
# --shard K/3: three disjoint shares of the suite, which merged hold the unsharded run's entries
# (the filter picks within each share, so the order is checked by the unit test, on whole
# shares); a shard's journal never resumes another's.
f='^quads/.*/160x120/'
for k in 1 2 3; do
  "$exe" bench --suite smoke --shard $k/3 --benchmark_filter="$f" --benchmark_out="$work/s$k.json" \
    --benchmark_out_format=json >/dev/null 2>"$work/log" || { cat "$work/log"; exit 1; }
done
"$exe" history merge "$work/s3.json" "$work/s1.json" "$work/s2.json" --out "$work/merged.json" \
  2>"$work/log" || { cat "$work/log"; exit 1; }
python3 - "$work/a.json" "$work/merged.json" "$work"/s?.json <<'PY'
import json, sys
names = lambda p: [b["run_name"] for b in json.load(open(p))["benchmarks"]]
whole, merged, parts = names(sys.argv[1]), names(sys.argv[2]), [names(p) for p in sys.argv[3:]]
assert sorted(merged) == sorted(whole) and len(merged) == len(whole), (merged, whole)
assert sum(map(len, parts)) == len(whole) and all(parts), [len(p) for p in parts]
assert not set(parts[0]) & set(parts[1]) and not set(parts[1]) & set(parts[2])
PY
python3 - "$work/s1.json" "$work/y.partial.jsonl" <<'PY'  # a journal that shard 1/3 began
import json, sys
with open(sys.argv[2], "w") as f:
    f.write(json.dumps({"context": json.load(open(sys.argv[1]))["context"]}) + "\n")
PY
if "$exe" bench --suite smoke --shard 2/3 --benchmark_filter="$f" --benchmark_out="$work/y.json" \
  --benchmark_out_format=json --resume >/dev/null 2>"$work/err"; then
  echo "FAIL: shard 2/3 resumed shard 1/3's journal"; exit 1
fi
grep -q "oitbench_shard '1/3'" "$work/err" || { cat "$work/err"; exit 1; }
echo "bench: JSON, compare.py, honest, doctored, bad-suite and shard cases behave"
