"""Series and their change points. A series is one entry of one suite on one device, one metric,
ordered by the commit each run names; a point is one run (the median of its repetitions; the
shards of a suite hold disjoint entries, so each run's shard adds its own points). Change points
come from E-Divisive means (MongoDB's signal-processing-algorithms, pinned in build/venv), each
with the permutation test's probability that the two sides are one distribution."""
import json
import math
import os
import re
import statistics
from dataclasses import dataclass, field

from . import store

# What a series measures: the frame (GPU frame clock, Google Benchmark's manual time), each pass,
# the process's CPU time and instructions per frame (every thread, so lavapipe's too: a CPU
# device's work, steady where its time is not), image error and memory.
FAMILIES = {
    "frame": lambda m: m == "real_time",
    "passes": lambda m: m.startswith("pass_") and m.endswith("_ms") and m != "pass_untimed_ms",
    "cpu": lambda m: m == "cpu_process_ms",
    "instructions": lambda m: m == "instructions",
    "error": lambda m: m == "rmse",
    "memory": lambda m: m == "bytes",
}
SEED = 20111206  # E-Divisive's permutations: the same history finds the same changes
PVALUE = 0.01
PERMUTATIONS = 199
RENAMES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "renames.json")


def device_label(run):
    """The device a series is of: a build other than Release is a series of its own."""
    build = run.get("build_type")
    return run["device"] if build in (None, "Release") else f"{run['device']} ({build} build)"


def family(metric):
    return next((f for f, test in FAMILIES.items() if test(metric)), None)


def load_renames(path=RENAMES):
    """[(suite or None, compiled pattern, replacement)]: entry names a change renamed, so that
    their series goes on under the new name."""
    if not os.path.isfile(path):
        return []
    with open(path) as f:
        items = json.load(f)
    return [(r.get("suite"), re.compile(r["from"]), r["to"]) for r in items]


def canonical(suite, name, renames):
    for s, pattern, to in renames:
        if s in (None, suite) and pattern.fullmatch(name):
            return pattern.sub(to, name)
    return name


@dataclass
class Point:
    run: dict
    values: list  # one per repetition

    @property
    def value(self):
        return statistics.median(self.values)


@dataclass
class Change:
    index: int  # the first point after the change
    before: float
    after: float
    probability: float  # permutation test: the chance the two sides are one distribution
    first: dict = field(default=None)  # the runs on either side
    last_before: dict = field(default=None)

    @property
    def ratio(self):
        return self.after / self.before if self.before else math.inf


@dataclass
class Series:
    suite: str
    entry: str
    device: str
    metric: str
    points: list
    changes: list = field(default_factory=list)

    @property
    def key(self):
        return (self.suite, self.entry, self.device, self.metric)


def build_series(engine, renames=None):
    """Every series in the history, ordered by suite, entry, device and metric; its points by
    commit date, then run date. Failed entries (an error message) are left out: no number."""
    renames = load_renames() if renames is None else renames
    run_by_id = {r["id"]: r for r in store.load_runs(engine)}
    order = {rid: i for i, rid in enumerate(run_by_id)}
    grouped = {}
    for run_id, name, _rep, error, metric, value in store.load_points(engine, family):
        if error is not None:
            continue
        run = run_by_id[run_id]
        key = (run["suite"], canonical(run["suite"], name, renames), device_label(run), metric)
        grouped.setdefault(key, {}).setdefault(run_id, []).append(value)
    out = []
    for key in sorted(grouped):
        points = [Point(run_by_id[rid], vals)
                  for rid, vals in sorted(grouped[key].items(), key=lambda kv: order[kv[0]])]
        out.append(Series(*key, points))
    return out


def detect(series, pvalue=PVALUE, permutations=PERMUTATIONS):
    """Fills series.changes: E-Divisive means on the log of the points (time and memory are
    positive, and a 1.3x step is the same size at 1 ms and at 100 ms)."""
    import numpy as np
    from signal_processing_algorithms.energy_statistics import energy_statistics as es

    values = [p.value for p in series.points]
    series.changes = []
    if len(values) < 4 or max(values) == min(values):
        return series
    x = np.log(values) if min(values) > 0 else np.asarray(values, dtype=float)
    np.random.seed(SEED)
    found = sorted(i for i in es.e_divisive(x, pvalue=pvalue, permutations=permutations) if i)
    bounds = [0] + found + [len(values)]
    for k, i in enumerate(found):
        before, after = x[bounds[k]:i], x[i:bounds[k + 2]]
        np.random.seed(SEED)
        p = es.get_energy_statistics_and_probabilities(before, after, permutations=permutations)
        series.changes.append(Change(
            index=i, before=statistics.median(values[bounds[k]:i]),
            after=statistics.median(values[i:bounds[k + 2]]), probability=float(p.e_pvalue),
            first=series.points[i].run, last_before=series.points[i - 1].run))
    return series


def detect_all(series, pvalue=PVALUE, permutations=PERMUTATIONS):
    return [detect(s, pvalue, permutations) for s in series]
