"""Fixture histories: results files as `oitbench bench` writes them (the context and the fields
the history reads), one per revision, each entry's repetitions drawn from the noise model in
noise.json (measured on lavapipe, 2 cores: see its `measured`) with a seed the tests commit."""
import json
import os
import random

HERE = os.path.dirname(os.path.abspath(__file__))
with open(os.path.join(HERE, "noise.json")) as f:
    NOISE = json.load(f)

ENTRIES = ["quads/linked-list/160x120", "quads/freepipe/160x120", "quads/depth-peeling/160x120",
           "teapot:tess=4/linked-list/160x120", "teapot:tess=4/weighted-blended/160x120"]


def draw(rng, metric, level, repetitions):
    """`repetitions` values of one metric around `level`: the machine's factor this run, the
    entry's this run, and each repetition's, lognormal with the sigmas measured."""
    n = NOISE[metric]
    machine = rng.lognormvariate(0, n["machine_sigma_log"])
    entry = rng.lognormvariate(0, n["run_sigma_log"])
    return [level * machine * entry * rng.lognormvariate(0, n["repetition_sigma_log"])
            for _ in range(repetitions)]


def results(revision, level, rng, repetitions=5, suite="smoke", step=None):
    """One run: every entry at `level[entry]` ms (and 1e7 times as many instructions), with the
    measured noise; `step` (entry, ratio) makes one entry that much slower in both."""
    benchmarks = []
    for e in ENTRIES:
        factor = step[1] if step and e == step[0] else 1.0
        times = draw(rng, "real_time", level[e] * factor, repetitions)
        counts = draw(rng, "instructions", 1e7 * level[e] * factor, repetitions)
        for i in range(repetitions):
            benchmarks.append({
                "name": f"{e}/iterations:10/manual_time", "run_name":
                f"{e}/iterations:10/manual_time", "run_type": "iteration", "repetitions":
                repetitions, "repetition_index": i, "iterations": 10, "real_time": times[i],
                "cpu_time": 0.1, "time_unit": "ms", "instructions": counts[i], "rmse": 0.0,
                "bytes": 1000.0})
    return {"context": {"date": "2026-12-01T12:00:00+00:00",
                        "oitbench_suite": suite, "oitbench_device": "llvmpipe (fixture)",
                        "oitbench_driver": "fixture", "oitbench_revision": revision},
            "benchmarks": benchmarks}


def history(n, seed, step_at=None, entry=None, ratio=1.3):
    """n runs at revisions r000..; from run `step_at` on, `entry` is `ratio` times slower."""
    rng = random.Random(seed)
    level = {e: 1.0 + 3.0 * i for i, e in enumerate(ENTRIES)}
    out = []
    for k in range(n):
        step = (entry, ratio) if step_at is not None and k >= step_at else None
        out.append(results(f"r{k:03d}", level, rng, step=step))
        out[-1]["context"]["date"] = f"2026-{1 + k // 28:02d}-{1 + k % 28:02d}T12:00:00+00:00"
    return out
