"""The report's tables as data (a header and rows of cell strings), rendered to Markdown here
and to HTML by the template; and the Pareto front."""
from .data import (EXTRA_ROWS, FAIL_FRACTION, TALK_FPS, TALK_ROWS, TALK_SCENES, base_scene,
                   devices)

MISSING = "---"


class Table:
    def __init__(self, header, rows, align=None, note=""):
        self.header, self.rows, self.note = header, rows, note
        self.align = align or ["left"] + ["right"] * (len(header) - 1)

    def markdown(self):
        rule = ["---:" if a == "right" else "---" for a in self.align]
        lines = ["| " + " | ".join(self.header) + " |", "| " + " | ".join(rule) + " |"]
        lines += ["| " + " | ".join(str(c) for c in r) + " |" for r in self.rows]
        return "\n".join(lines) + "\n"


def default_row(runs, device, technique, scene, prefer_extent="1024x768", knobs=None,
                samples=1, failed=False):
    """The entry of a technique on a scene with default knobs (or these), one sample per pixel
    (or these), the preferred extent first; with `failed`, failed entries too."""
    picks = [r for run in runs if run.device == device for r in run.rows
             if r["technique"] == technique and r["scene"] == scene
             and r["knobs"] == (knobs or {}) and r.samples == samples
             and (failed or (not r.failed and r.get("gpu_ms")))]
    picks.sort(key=lambda r: (r["extent"] != prefer_extent, r["suite"] != "talk"))
    return picks[0] if picks else None


def fps(row):
    return 1000.0 / row["gpu_ms"] if row and row.get("gpu_ms") else None


def talk_cells(runs):
    """{(technique, scene, source): (fps, ratio to linked list)}; source is 'talk' or a device."""
    cells = {}
    for _, tech in TALK_ROWS + [(t, t) for t in EXTRA_ROWS]:
        for _, scene in TALK_SCENES:
            talk, talk_ll = TALK_FPS.get(tech, {}).get(scene), TALK_FPS["linked-list"][scene]
            if talk:
                cells[(tech, scene, "talk")] = (talk, talk / talk_ll)
            for d in devices(runs):
                ours, ll = fps(default_row(runs, d, tech, scene)), fps(default_row(runs, d, "linked-list", scene))
                if ours:
                    cells[(tech, scene, d)] = (ours, ours / ll if ll else None)
    return cells


def format_cell(cell):
    if not cell:
        return MISSING
    value, ratio = cell
    digits = 0 if value >= 100 else 1 if value >= 10 else 2  # three significant figures or more
    text = f"{value:.{digits}f} fps"
    return f"{text} (x{ratio:.2f})" if ratio else text


def talk_table(runs, extra=False):
    cells = talk_cells(runs)
    sources = ([] if extra else ["talk"]) + devices(runs)
    header = ["technique"] + [f"{label}: {s}" for label, _ in TALK_SCENES for s in sources]
    rows = []
    for label, tech in ([(t, t) for t in EXTRA_ROWS] if extra else TALK_ROWS):
        rows.append([label] + [format_cell(cells.get((tech, scene, s)))
                               for _, scene in TALK_SCENES for s in sources])
    return Table(header, rows)


def memory_table(runs):
    header = ["technique"] + [f"{label}: {d}" for label, _ in TALK_SCENES for d in devices(runs)]
    rows = []
    for _, tech in TALK_ROWS + [(t, t) for t in EXTRA_ROWS]:
        line = [tech]
        for _, scene in TALK_SCENES:
            for d in devices(runs):
                r = default_row(runs, d, tech, scene)
                line.append(f"{r['bytes'] / 2**20:.1f} MiB ({r['bytes_per_fragment']:.0f} B/fragment)"
                            if r and "bytes" in r else MISSING)
        rows.append(line)
    return Table(header, rows)


AA_ROWS = [(t, {}) for _, t in TALK_ROWS] + [(t, {}) for t in EXTRA_ROWS] + [
    ("linked-list", {"per_pixel_resolve": 1})]


def aa_table(runs, samples=4):
    """The cost of anti-aliasing: time and memory at `samples` against one sample, per device
    and talk scene. Memory counts the technique's own and the frame targets (multisampled)."""
    header = ["technique"] + [f"{label}: {d}" for label, _ in TALK_SCENES for d in devices(runs)]
    rows = []
    for tech, knobs in AA_ROWS:
        line = [tech + "".join(f" {k}={v}" for k, v in knobs.items())]
        for _, scene in TALK_SCENES:
            for d in devices(runs):
                one = default_row(runs, d, tech, scene)
                many = default_row(runs, d, tech, scene, prefer_extent=f"1024x768x{samples}",
                                   knobs=knobs, samples=samples, failed=True)
                if many is not None and many.unsupported:
                    line.append("unsupported")
                elif one is None or many is None or many.failed:
                    line.append(MISSING)
                else:
                    mem = lambda r: r.get("bytes", 0) + r.get("bytes_shared", 0)  # noqa: E731
                    line.append(f"x{many['gpu_ms'] / one['gpu_ms']:.2f} time, "
                                f"x{mem(many) / max(mem(one), 1):.2f} memory")
        rows.append(line)
    note = (f"GPU frame time and memory (the technique's own plus the frame targets) at "
            f"{samples} samples per pixel over the same at one sample, 1024x768. unsupported: the "
            f"technique says it cannot run multisampled; `---`: not measured.")
    return Table(header, rows, note=note)


def pareto_front(points):
    """Indices of the points no other point beats on both (time, error), sorted by time.
    A point is dominated when another is no slower and no less exact, and better in one."""
    front = []
    for i, (t, e) in enumerate(points):
        dominated = any((t2 <= t and e2 <= e) and (t2 < t or e2 < e)
                        for j, (t2, e2) in enumerate(points) if j != i)
        if not dominated:
            front.append(i)
    return sorted(front, key=lambda i: (points[i][0], points[i][1]))


def fails(row):
    return (row.failed and not row.unsupported) or row.get("frac_over_2_255", 0) > FAIL_FRACTION


def stability_table(run):
    """Technique x stress scene: error, lost fragments, passes; 'FAILS' where the method breaks."""
    scenes = sorted({r["scene"] for r in run.rows})
    techniques = sorted({r["technique"] for r in run.rows})
    by = {(r["technique"], r["scene"]): r for r in run.rows if not r["knobs"]}
    rows = []
    for t in techniques:
        line = [t]
        for s in scenes:
            r = by.get((t, s))
            if r is None:
                line.append(MISSING)
            elif r.unsupported:
                line.append("unsupported")
            elif r.failed:
                line.append("FAILS: " + (r.get("error_message", "") or "error")[:60])
            else:
                mark = "FAILS " if fails(r) else ""
                line.append(f"{mark}{100 * r.get('frac_over_2_255', 0):.2f}% px, "
                            f"{r.get('dropped', 0):.0f} lost, {r.get('passes', 0):.0f} pass")
        rows.append(line)
    note = (f"Each cell: pixels off by over 2/255, fragments lost (dropped, unpeeled, collided), "
            f"geometry passes. FAILS: over {100 * FAIL_FRACTION:.0f}% of pixels off, or the "
            f"technique could not run.")
    return Table(["technique"] + scenes, rows, note=note)


def entries_table(run):
    header = ["entry", "GPU ms per pass", "frame ms", "fps", "memory MiB", "B/fragment",
              "dropped", "RMSE", "max error", "pixels > 2/255"]
    rows = []
    for r in sorted(run.rows, key=lambda r: r["name"]):
        if r.failed:
            rows.append([r["name"], "failed: " + r.get("error_message", "")] + [""] * 8)
            continue
        passes = ", ".join(f"{k} {v:.2f}" for k, v in r.passes_ms().items())
        rows.append([r["name"], passes, f"{r['gpu_ms']:.3f}", f"{1000 / r['gpu_ms']:.1f}",
                     f"{r.get('bytes', 0) / 2**20:.2f}", f"{r.get('bytes_per_fragment', 0):.1f}",
                     f"{r.get('dropped', 0):.0f}", f"{r.get('rmse', 0):.5f}",
                     f"{r.get('max_error', 0) * 255:.0f}/255",
                     f"{100 * r.get('frac_over_2_255', 0):.3f}%"])
    return Table(header, rows, align=["left", "left"] + ["right"] * 8)
