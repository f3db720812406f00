#!/usr/bin/env python3
"""Turns `oitbench bench` results (Google Benchmark JSON) into report.md: the talk's table beside
ours, then one row per entry with GPU ms per pass, memory and error against the reference.
Several results files (say lavapipe and an H100) go side by side, labelled by device."""
import argparse
import json
import os
import re
import sys

# The talk's table (McKee, AMD 2011; Radeon HD 5870 era), in fps.
TALK_FPS = {
    "linked-list": {"teapot": 743, "dragon": 338},
    "precalc": {"teapot": 285, "dragon": 143},
    "depth-peeling": {"teapot": 579, "dragon": 45},
    "bucket-depth-peeling": {"dragon": 256},
    "dual-depth-peeling": {"dragon": 94},
}
TALK_ROWS = [("Linked List", "linked-list"), ("Precalc", "precalc"),
             ("Depth Peeling", "depth-peeling"), ("Bucket Depth Peeling", "bucket-depth-peeling"),
             ("Dual Depth Peeling", "dual-depth-peeling")]
EXTRA_ROWS = ["unsorted-blend", "linked-list-aggregated", "freepipe",
              "bucket-depth-peeling-adaptive"]


def load(path):
    with open(path) as f:
        j = json.load(f)
    device = j.get("context", {}).get("oitbench_device", os.path.basename(path))
    entries = {}
    for b in j.get("benchmarks", []):
        if b.get("run_type", "iteration") != "iteration":
            continue
        name = re.sub(r"/iterations:\d+|/manual_time|/repeats:\d+", "", b.get("run_name", b["name"]))
        scene, technique, *knobs, extent = name.split("/")
        entries.setdefault(name, []).append(dict(b, scene=scene, technique=technique,
                                                 knobs=knobs, extent=extent))
    # Repetitions: keep the one with the median GPU time.
    rows = []
    for name, runs in entries.items():
        runs.sort(key=lambda r: r.get("real_time", 0))
        rows.append(runs[len(runs) // 2])
    return device, rows


def base_scene(scene):
    return scene.split(":")[0]


def fps(row):
    return 1000.0 / row["gpu_ms"] if row.get("gpu_ms") else None


def talk_table(results):
    """Our fps and the talk's for each cell, with both ratios to Linked List."""
    out = []
    head = "| technique |"
    rule = "|---|"
    for device, _ in results:
        for scene in ("Teapot", "Dragon"):
            head += f" {scene}: {device} fps (x LL) | {scene}: talk fps (x LL) |"
            rule += "---:|---:|"
    out += [head, rule]

    def cell_ours(rows, tech, scene):
        picks = [r for r in rows if r["technique"] == tech and base_scene(r["scene"]) == scene
                 and not r["knobs"] and "error_occurred" not in r and r.get("gpu_ms")]
        return fps(picks[0]) if picks else None

    for label, tech in TALK_ROWS + [(t, t) for t in EXTRA_ROWS]:
        line = f"| {label} |"
        for device, rows in results:
            for scene in ("teapot", "dragon"):
                ours, ll = cell_ours(rows, tech, scene), cell_ours(rows, "linked-list", scene)
                line += (f" {ours:.1f} (x{ours / ll:.2f}) |" if ours and ll else " --- |")
                talk, talk_ll = TALK_FPS.get(tech, {}).get(scene), TALK_FPS["linked-list"][scene]
                line += f" {talk} (x{talk / talk_ll:.2f}) |" if talk else " --- |"
        out.append(line)
    return "\n".join(out) + "\n"


def entries_table(device, rows):
    out = [f"### {device}\n",
           "| entry | GPU ms per pass | frame ms | fps | memory MiB | B/fragment | dropped | RMSE | max error | pixels > 2/255 |",
           "|---|---|---:|---:|---:|---:|---:|---:|---:|---:|"]
    for r in sorted(rows, key=lambda r: (r["scene"], r["technique"], r["knobs"], r["extent"])):
        name = "/".join([r["scene"], r["technique"], *r["knobs"], r["extent"]])
        if r.get("error_occurred"):
            out.append(f"| {name} | failed: {r.get('error_message', '')} | | | | | | | | |")
            continue
        passes = ", ".join(f"{k[5:-3]} {v:.2f}" for k, v in r.items()
                           if k.startswith("pass_") and k.endswith("_ms"))
        out.append(f"| {name} | {passes} | {r['gpu_ms']:.2f} | {1000 / r['gpu_ms']:.1f} | "
                   f"{r['bytes'] / 2**20:.2f} | {r['bytes_per_fragment']:.1f} | {r['dropped']:.0f} | "
                   f"{r.get('rmse', 0):.5f} | {r.get('max_error', 0) * 255:.0f}/255 | "
                   f"{100 * r.get('frac_over_2_255', 0):.3f}% |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("results", nargs="+", help="Google Benchmark JSON from `oitbench bench`")
    ap.add_argument("--out", required=True, help="Markdown file to write")
    args = ap.parse_args()
    try:
        results = [load(p) for p in args.results]
    except (OSError, ValueError, KeyError) as e:
        sys.exit(f"table.py: cannot read results: {e}")
    text = ["# oitbench results\n",
            "## The talk's table\n",
            "fps from GPU timestamps (our frame: opaque pass plus the technique's passes), the "
            "talk's fps (Radeon HD 5870 era), and in parentheses each one's ratio to Linked List. "
            "`---`: not measured.\n",
            talk_table(results), "## Every entry\n"]
    text += [entries_table(d, rows) for d, rows in results]
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write("\n".join(text))
    os.replace(tmp, args.out)


if __name__ == "__main__":
    main()
