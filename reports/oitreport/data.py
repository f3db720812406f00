"""Loading results: one Run per results file, its rows one per benchmark entry."""
import copy
import datetime
import json
import math
import os
import re

# The talk's table (McKee, AMD 2011; Radeon HD 5870 era), in fps.
# The talk's table (fps, Radeon HD 5870 era): its rows in order, each its label, our technique
# and its fps per scene ("---" where it has none). The rows and the fps below are read off it.
TALK_TABLE = [("Linked List", "linked-list", {"teapot": 743, "dragon": 338}),
              ("Precalc", "precalc", {"teapot": 285, "dragon": 143}),
              ("Depth Peeling", "depth-peeling", {"teapot": 579, "dragon": 45}),
              ("Bucket Depth Peeling", "bucket-depth-peeling", {"dragon": 256}),
              ("Dual Depth Peeling", "dual-depth-peeling", {"dragon": 94})]
TALK_ROWS = [(label, technique) for label, technique, _ in TALK_TABLE]
TALK_FPS = {technique: fps for _, technique, fps in TALK_TABLE}
TALK_SCENES = [("Teapot", "teapot"), ("Dragon", "dragon")]
# A technique "fails" a scene when more pixels than this are off by over 2/255.
FAIL_FRACTION = 0.01
# Workloads bench runs that are not OIT techniques: their entries' technique and the suites that
# run them (their passes in frame order: the file's context, workloads()). The OIT sections read
# the runs without them (oit_runs); each has its own section (shadowing.py).
WORKLOAD_TECHNIQUES = {"shadow"}
WORKLOAD_SUITES = {"shadowing"}


def registry(run):
    """{technique: its registration} from a results file's context (oitbench_techniques), or
    {} for files written before bench recorded it."""
    techniques = run.context.get("oitbench_techniques") if run else None
    if not isinstance(techniques, list):
        return {}
    return {t["name"]: t for t in techniques if isinstance(t, dict) and "name" in t}


def workloads(run):
    """{workload: {"passes": [...]}} from a results file's context (oitbench_workloads), or {}
    for files written before bench recorded it."""
    found = run.context.get("oitbench_workloads") if run else None
    return found if isinstance(found, dict) else {}


def extra_rows(runs):
    """Every technique the files register or measured, but the talk's rows, by name."""
    talk = {t for _, t in TALK_ROWS}
    names = set()
    for run in runs:
        if run.suite not in WORKLOAD_SUITES:
            names |= set(registry(run)) or {r["technique"] for r in run.rows}
    return sorted(names - talk - WORKLOAD_TECHNIQUES)


def pass_order(registration):
    """A frame's passes in order: the harness's opaque pass, the technique's as registered
    (peel passes summed into one), the harness's multisample resolve, and what no pass covered."""
    own = ["peel passes" if p == "peel *" else p for p in registration.get("passes", [])]
    return ["opaque"] + own + ["sample resolve", "untimed"]


class ResultsError(Exception):
    pass


def short_device(name):
    """'llvmpipe (LLVM 15.0.6, 256 bits)' -> 'llvmpipe'; 'NVIDIA H100 80GB HBM3' stays."""
    return re.sub(r"\s*\(.*\)$", "", name).strip() or name


def base_scene(scene):
    return scene.split(":")[0]


class Row(dict):
    """One benchmark entry: Google Benchmark's fields and counters, plus the parsed name.
    `run` is the Run (results file) it came from."""
    run = None

    def value(self, key):
        """A measured number, or None where it is missing: the entry failed, or has no such
        counter, or it is not a number. Never a default: missing is not zero."""
        if key == "flip":  # computed from the artifacts, not a counter
            from . import perceptual
            return None if self.failed else perceptual.mean_flip(self)
        v = None if self.failed else self.get(key)
        if isinstance(v, bool) or not isinstance(v, (int, float)) or math.isnan(v):
            return None
        return float(v)

    @property
    def failed(self):
        return bool(self.get("error_occurred"))

    @property
    def unsupported(self):
        """The technique said it cannot run at this sample count: data, not a failure."""
        return self.failed and str(self.get("error_message") or "").startswith("not supported")

    @property
    def samples(self):
        parts = self["extent"].split("x")
        return int(parts[2]) if len(parts) > 2 else 1

    @property
    def knob_text(self):
        return ",".join(f"{k}={v}" for k, v in self["knobs"].items())

    @property
    def label(self):
        return self["technique"] + (f" {self.knob_text}" if self["knobs"] else "")

    @property
    def pixels(self):
        w, h = self["extent"].split("x")[:2]
        return int(w) * int(h)

    @property
    def registration(self):
        return registry(self.run).get(self["technique"], {})

    @property
    def trained(self):
        """Whether a learned technique's weights were fit to this entry's kind of scene (its
        registration's `trained_on` names a scene of the same name before ':'): its error there
        is not judged, nor drawn on the Pareto fronts."""
        kinds = {str(s).split(":")[0] for s in self.registration.get("trained_on") or []}
        return str(self["scene"]).split(":")[0] in kinds

    @property
    def approximate(self):
        return self.registration.get("kind") == "approximate"

    def error_bound(self):
        """The registration's stated bound for this entry's scene and knobs ({"rmse", "over"}),
        or None. A bound without knobs (files before bounds named them) holds at the defaults;
        both sides are compared with every knob filled in."""
        for b in self.registration.get("error_bounds") or []:
            if not isinstance(b, dict) or b.get("scene") != self["scene"]:
                continue
            if self.full_knobs(b.get("knobs") or {}) == self.full_knobs():
                return b
        return None

    def full_knobs(self, knobs=None):
        """Every knob of the registration: the defaults, with `knobs` (an entry's, which names
        only those it sets; this entry's when None) over them."""
        out = self.default_knobs()
        out.update(self["knobs"] if knobs is None else knobs)
        return out

    def default_knobs(self):
        """The registration's knobs at their defaults, as results write them (names for the
        values that have one)."""
        out = {}
        for k in self.registration.get("knobs") or []:
            names = {v: n for n, v in (k.get("names") or {}).items()}
            d = k["default"]
            out[k["name"]] = names[d] if names.get(d, str(d)) != str(d) else d
        return out

    def passes_ms(self):
        """GPU ms per pass in frame order, peel passes summed into one. (Google Benchmark
        writes counters sorted by name: the order is the technique's registered one, from the
        file's context; by name, opaque first, in files without it.)"""
        out = {}
        for k, v in self.items():
            if k.startswith("pass_") and k.endswith("_ms"):
                name = k[5:-3].replace("_", " ")
                if re.fullmatch(r"peel \d+", name):
                    name = "peel passes"
                out[name] = out.get(name, 0.0) + v
        workload = workloads(self.run).get(self["technique"])
        order = (workload["passes"] + ["untimed"] if workload else
                 pass_order(registry(self.run).get(self["technique"], {})))
        rank = {n: i for i, n in enumerate(order)}
        return dict(sorted(out.items(), key=lambda kv: (rank.get(kv[0], len(rank)), kv[0])))


def parse_date(text):
    """Google Benchmark's context `date` ("2026-12-14T20:26:42+00:00") as an aware datetime
    (naive ones read as UTC), or None when absent or unreadable."""
    if not isinstance(text, str):
        return None
    try:
        when = datetime.datetime.fromisoformat(text.strip())
    except ValueError:
        return None
    return when if when.tzinfo else when.replace(tzinfo=datetime.timezone.utc)


def context_text(context, key):
    v = context.get(key)
    return None if v is None or v == "" else str(v)


# What names a results file made under the validation layers (bench --validate):
# bench records it in its context (VALIDATION_KEY: "on" or "off"); files made before it did are
# known by the name scripts/device-run.sh gives them, SUITE-validate.json.
VALIDATION_SUFFIX = "-validate"
VALIDATION_KEY = "oitbench_validation"


def under_validation(path, context):
    """Whether a results file was made under the Vulkan validation layers: a correctness run,
    its times slowed by the layers."""
    said = context_text(context, VALIDATION_KEY)
    if said is not None:
        return said.lower() not in ("false", "0", "no", "off")
    return os.path.splitext(os.path.basename(path))[0].endswith(VALIDATION_SUFFIX)


class Run:
    """One results file: its rows, and where it came from (its context's oitbench_ keys)."""

    def __init__(self, path, device, suite, rows, artifacts, context=None):
        self.path, self.device, self.suite, self.rows, self.artifacts = (
            path, device, suite, rows, artifacts)
        context = context or {}
        self.context = context
        self.full_device = context_text(context, "oitbench_device")
        self.driver = context_text(context, "oitbench_driver")
        self.revision = context_text(context, "oitbench_revision")
        self.date = context_text(context, "date")
        self.when = parse_date(self.date)
        self.note = context_text(context, "oitbench_note")
        # Files without the key (older ones) are complete.
        self.complete = str(context.get("oitbench_complete", "true")).lower() not in (
            "false", "0", "no")
        self.entries_text = context_text(context, "oitbench_entries")
        # Made under the validation layers: what it found counts, its times do not (timed).
        self.validation = under_validation(path, context)
        self.name = os.path.basename(path)  # provenance.label_runs makes names unique
        self.tag = slug(device)  # for chart file names; unique per device and suite there
        self.older = False  # from a revision other than the newest-dated file's (provenance)
        for r in rows:
            r.run = self

    @property
    def dirty(self):
        return bool(self.revision) and self.revision.endswith("-dirty")

    def find(self, technique, scene, extent, knobs=None):
        """This file's entry of a technique on a scene at an extent with these knobs."""
        for r in self.rows:
            if (r["technique"], r["scene"], r["extent"], r["knobs"]) == (
                    technique, scene, extent, knobs or {}):
                return r
        return None

    def image_for(self, entry_name):
        """Path of an entry's image from the artifacts manifest, or None."""
        if not self.artifacts:
            return None
        e = self.artifacts["manifest"]["entries"].get(entry_name)
        return os.path.join(self.artifacts["dir"], e["image"]) if e else None


def parse_name(name):
    name = re.sub(r"/iterations:\d+|/manual_time|/repeats:\d+|_(mean|median|stddev|cv)$", "", name)
    parts = name.split("/")
    if len(parts) < 3:
        raise ResultsError(f"benchmark name '{name}' is not scene/technique/[knobs/]extent")
    knobs = {}
    for p in parts[2:-1]:
        k, _, v = p.partition(":")
        knobs[k] = int(v) if v.lstrip("-").isdigit() else v
    return name, parts[0], parts[1], knobs, parts[-1]


def slug(text):
    return "".join(c if c.isalnum() else "-" for c in text).strip("-").lower()


def later(a, b):
    """Whether date a is later than date b; a missing date is the oldest."""
    return a is not None and (b is None or a > b)


def newest(runs):
    """The run with the newest context date; the first given on a tie or without dates."""
    best = None
    for run in runs:
        if best is None or later(run.when, best.when):
            best = run
    return best


def find_artifacts(path, context):
    candidates = []
    if context.get("oitbench_artifacts"):
        a = context["oitbench_artifacts"]
        candidates += [a, os.path.join(os.path.dirname(path), os.path.basename(a))]
    candidates.append(os.path.splitext(path)[0] + ".artifacts")
    for d in candidates:
        m = os.path.join(d, "manifest.json")
        if os.path.isfile(m):
            with open(m) as f:
                return {"dir": d, "manifest": json.load(f)}
    return None


def load(path):
    try:
        with open(path) as f:
            j = json.load(f)
    except (OSError, ValueError) as e:
        raise ResultsError(f"cannot read {path}: {e}") from e
    if not isinstance(j, dict) or not isinstance(j.get("benchmarks"), list):
        raise ResultsError(f"{path} is not Google Benchmark JSON (no 'benchmarks' list)")
    context = j.get("context") if isinstance(j.get("context"), dict) else {}
    device = short_device(context.get("oitbench_device", os.path.basename(path)))
    suite = context.get("oitbench_suite", os.path.splitext(os.path.basename(path))[0])
    grouped = {}
    for b in j["benchmarks"]:
        if not isinstance(b, dict) or b.get("run_type", "iteration") != "iteration":
            continue
        name, scene, technique, knobs, extent = parse_name(b.get("run_name", b.get("name", "")))
        grouped.setdefault(name, []).append(Row(b, name=name, scene=scene, technique=technique,
                                                knobs=knobs, extent=extent, device=device,
                                                suite=suite))
    rows = []
    for runs in grouped.values():  # repetitions: keep the median GPU time (failed ones last)
        runs.sort(key=lambda r: (r.value("real_time") is None, r.value("real_time") or 0.0))
        rows.append(runs[len(runs) // 2])
    return Run(path, device, suite, rows, find_artifacts(path, context), context)


def is_workload(row):
    return row["technique"] in WORKLOAD_TECHNIQUES


def oit_view(run):
    """What the OIT sections read of a results file: the file itself, or a copy (the same
    labels, the same rows) without the entries of workloads that are not OIT techniques; None
    for a workload's own suite."""
    if run.suite in WORKLOAD_SUITES:
        return None
    if not any(is_workload(r) for r in run.rows):
        return run
    view = copy.copy(run)
    view.rows = [r for r in run.rows if not is_workload(r)]
    return view


def oit_runs(runs):
    """The files as the OIT sections read them (oit_view), after provenance.label_runs."""
    return [v for v in map(oit_view, runs) if v is not None]


def timed(runs):
    """The files whose numbers the tables and figures show: all but those made under the
    validation layers, whose times the layers slow (whether or not a file of the same suite and
    device without them was given). What such a file found, its failed entries and validation
    messages among them, counts in the summary's What failed where; its entries are in Every
    entry and the file in Provenance."""
    return [r for r in runs if not r.validation]


def devices(runs):
    """Device labels in the order given, each once."""
    out = []
    for r in runs:
        if r.device not in out:
            out.append(r.device)
    return out
