#!/usr/bin/env bash
# A stopped bench run loses nothing: SIGINT after the first entries leaves the old results file
# untouched (or a valid one), a journal of every finished entry, and --resume completes it to
# the entries of an uninterrupted run; SIGKILL mid-run leaves a journal of whole lines that
# --resume completes, a torn last line included.
set -euo pipefail
exe="$1"
work=$(mktemp -d)
trap 'kill -9 $(jobs -p) 2>/dev/null || true; rm -rf "$work"' EXIT
filter='^quads/'
bench() { "$exe" bench --suite smoke --benchmark_filter="$filter" "$@"; }
# In the background as the process itself (not a subshell), so signals reach it.
bench_bg() { exec "$exe" bench --suite smoke --benchmark_filter="$filter" "$@"; }
fail() { echo "FAIL: $*"; for f in "$work"/*.log; do echo "--- $f"; cat "$f"; done; exit 1; }
# Waits until the journal has N entry lines (plus its context line).
wait_entries() {
  for _ in $(seq 600); do
    [ -f "$1" ] && [ "$(grep -c '"entry"' "$1" || true)" -ge "$2" ] && return 0
    sleep 0.1
  done
  fail "the journal $1 never reached $2 entries"
}
# Entry names and their counters (everything but times), as one canonical text per file.
summary() {
  python3 - "$1" <<'PY'
import json, sys
j = json.load(open(sys.argv[1]))
skip = ("real_time", "cpu_time", "gpu_ms", "technique_ms", "cpu_ms", "fps", "cpu_process_ms",
        "instructions")
for b in j["benchmarks"]:
    print(b["name"], sorted((k, v) for k, v in b.items()
                            if not k.startswith("pass_") and k not in skip and
                            k not in ("family_index", "per_family_instance_index")))
PY
}

bench --benchmark_out="$work/full.json" >/dev/null 2>"$work/full.log" || fail "uninterrupted run"
[ ! -e "$work/full.partial.jsonl" ] || fail "a complete run left its journal"
total=$(python3 -c "import json,sys; print(len(json.load(open(sys.argv[1]))['benchmarks']))" "$work/full.json")

# SIGINT after two entries, over an existing complete results file.
cp "$work/full.json" "$work/r.json"
(bench_bg --benchmark_out="$work/r.json" --artifacts="$work/art" >/dev/null 2>"$work/int.log") &
pid=$!
wait_entries "$work/r.partial.jsonl" 2
kill -INT $pid
rc=0; wait $pid || rc=$?
[ "$rc" -ne 0 ] || fail "a stopped run exited 0"
cmp -s "$work/full.json" "$work/r.json" || fail "the complete results file was replaced by an incomplete one"
python3 - "$work/r.incomplete.json" "$work/r.partial.jsonl" "$total" <<'PY' || fail "incomplete file or journal"
import json, sys
inc = json.load(open(sys.argv[1]))
ctx = inc["context"]
assert ctx["oitbench_complete"] == "false", ctx
done, of = ctx["oitbench_entries"].split(" of ")
assert int(of) == int(sys.argv[3]) and 2 <= int(done) < int(of), ctx["oitbench_entries"]
lines = [json.loads(l) for l in open(sys.argv[2])]
assert "context" in lines[0]
entries = [l for l in lines if "entry" in l]
assert len(entries) == int(done), (len(entries), done)
assert [b["name"] for e in entries for b in e["benchmarks"]] == [b["name"] for b in inc["benchmarks"]]
PY
bench --benchmark_out="$work/r.json" --artifacts="$work/art" --resume >/dev/null \
  2>"$work/resume.log" || fail "resume"
grep -q "resuming" "$work/resume.log" || fail "resume did not say what it kept"
[ ! -e "$work/r.partial.jsonl" ] || fail "the journal outlived the completed run"
diff <(summary "$work/full.json") <(summary "$work/r.json") >"$work/diff.log" ||
  fail "the resumed results differ from an uninterrupted run's"
python3 - "$work/art/manifest.json" "$work/full.json" <<'PY' || fail "the artifacts' manifest lost entries on resume"
import json, sys
m = json.load(open(sys.argv[1]))
ran = [b for b in json.load(open(sys.argv[2]))["benchmarks"] if not b.get("error_occurred")]
assert len(m["entries"]) == len(ran), (len(m["entries"]), len(ran))
PY

# SIGKILL mid-run, then a torn last line: resume reruns that entry.
(bench_bg --benchmark_out="$work/k.json" >/dev/null 2>"$work/kill.log") &
pid=$!
wait_entries "$work/k.partial.jsonl" 3
kill -KILL $pid
wait $pid 2>/dev/null || true
[ ! -e "$work/k.json" ] || fail "a killed run wrote a results file"
python3 - "$work/k.partial.jsonl" <<'PY' || fail "the journal of a killed run is not whole JSON lines"
import json, sys
for line in open(sys.argv[1]):
    json.loads(line)
PY
printf '{"entry": "quads/precalc/160x120", "bench' >>"$work/k.partial.jsonl"
bench --benchmark_out="$work/k.json" --resume >/dev/null 2>"$work/resume2.log" || fail "resume after a kill"
grep -q "torn last line" "$work/resume2.log" || fail "the torn line was not reported"
diff <(summary "$work/full.json") <(summary "$work/k.json") >"$work/diff.log" ||
  fail "the results resumed after a kill differ from an uninterrupted run's"

# A journal of another revision is refused, not mixed in.
(bench_bg --benchmark_out="$work/x.json" >/dev/null 2>"$work/x.log") &
pid=$!
wait_entries "$work/x.partial.jsonl" 1
kill -KILL $pid
wait $pid 2>/dev/null || true
sed -i '1s/"oitbench_revision":"[^"]*"/"oitbench_revision":"0123abcd"/' "$work/x.partial.jsonl"
if bench --benchmark_out="$work/x.json" --resume >/dev/null 2>"$work/x.log"; then
  fail "a journal of another revision was resumed"
fi
grep -q "oitbench_revision '0123abcd'" "$work/x.log" || fail "the refusal does not name the revision"
if "$exe" bench --suite smoke --resume >/dev/null 2>"$work/x.log"; then fail "--resume without a file"; fi
# Repetitions: an entry's repetitions and aggregates come in two reports; both land, once.
"$exe" bench --suite smoke --benchmark_filter='^quads/(precalc|freepipe)/160x120/' \
  --benchmark_repetitions=2 --benchmark_out="$work/rep.json" >/dev/null 2>"$work/rep.log" ||
  fail "repetitions"
python3 - "$work/rep.json" <<'PY' || fail "repetitions and aggregates are not all in the file"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["context"].get("oitbench_complete") != "false", j["context"]
for e in ("quads/precalc/160x120", "quads/freepipe/160x120"):
    runs = [b for b in j["benchmarks"] if b["name"].startswith(e + "/")]
    kinds = sorted(b.get("aggregate_name", "iteration") for b in runs)
    assert kinds.count("iteration") == 2 and "mean" in kinds and "median" in kinds, (e, kinds)
PY
# SIGINT amid an entry's repetitions: that entry runs them all (Google Benchmark aborts on an
# entry whose repetitions disagree), later ones are left, and the run stops as stopped.
(bench_bg --benchmark_repetitions=20 --benchmark_out="$work/ri.json" >/dev/null 2>"$work/ri.log") &
pid=$!
wait_entries "$work/ri.partial.jsonl" 1
kill -INT $pid
rc=0; wait $pid || rc=$?
[ "$rc" = 130 ] || fail "a run stopped amid repetitions exited $rc, not 130"
python3 - "$work/ri.json" <<'PY' || fail "a stopped entry's repetitions are not whole"
import json, sys
j = json.load(open(sys.argv[1]))
assert j["context"]["oitbench_complete"] == "false", j["context"]
runs = {}
for b in j["benchmarks"]:
    if b.get("run_type") == "iteration":
        runs.setdefault(b["run_name"], []).append(b)
assert runs
for name, rs in runs.items():  # 20 that ran, or 20 the device cannot run (data), never a mix
    errors = {r.get("error_message") for r in rs}
    assert len(rs) == 20 and len(errors) == 1 and "stopped before it ran" not in errors, (name, errors)
PY
# A filter that matches nothing leaves an existing results file alone.
cp "$work/full.json" "$work/keep.json"
bench --benchmark_filter='^no-such-entry' --benchmark_out="$work/keep.json" >/dev/null \
  2>"$work/none.log" || true
cmp -s "$work/full.json" "$work/keep.json" || fail "a run that measured nothing replaced the results"
echo "resume: SIGINT (between entries and amid repetitions), SIGKILL, a torn line, a foreign journal, repetitions and an empty filter behave ($total entries)"
