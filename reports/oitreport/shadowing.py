"""Indirect shadowing: not an OIT technique but the second half of the 2011 AMD talk ("Real-Time
Concurrent Linked List Construction on the GPU"): a 3D grid whose cells hold linked lists of the
blocker triangles, rebuilt every frame, and rays from each pixel towards samples of a reflective
shadow map walked through it (3D DDA) so that one-bounce indirect light is blocked. Its entries
(technique `shadow`, suite `shadowing`) have no registration, error or fragments; the OIT
sections leave them out (data.oit_runs) and this one shows them: the talk's figures beside ours,
a table, list lengths, two charts and the images per device, each from one results file."""
import os
import re
import shutil

from .cells import MISSING, Table, mark, num
from .data import devices, slug
from .provenance import source
from .shadowing_charts import fps_grid_chart, rays_chart
from .shadowing_rows import (SUITE, TALK_FPS, TALK_RAYS, TALK_TRIANGLES, frame_fps, ordered,
                             shadow_rows, si)
from .tables import choose, natural

TALK_SOURCE = "talk: Radeon HD 5870, 1024x768"
PASSES = [("gbuffer", "G-buffer"), ("rsm", "RSM"), ("grid_build", "grid build"),
          ("indirect", "indirect"), ("rays", "rays"), ("composite", "composite")]
VIEWS = [("direct", "direct light only"), ("indirect", "indirect, not blocked"),
         ("blocked", "indirect, blocked"), ("difference", "difference: the light blocked")]
INTRO = ("Not an OIT technique: the second half of the talk. Every frame a 3D grid over the scene "
         "is rebuilt, each cell a linked list of the blocker triangles that touch it (the "
         "per-pixel lists' construction, in 3D); rays from each pixel towards samples of a "
         "reflective shadow map (RSM) walk the grid (3D DDA) and test the triangles of each cell "
         "they cross, so one-bounce indirect light is blocked. Knobs, where an entry sets them: "
         "`grid` (cells per side), `animate` (degrees the geometry turns each frame), and the "
         "suite's others; `defaults`: none set. Each device's numbers come from one results file "
         "(of the `shadowing` suite first, then the newest-dated). Failed entries show as FAILED, "
         "never as numbers; `---`: not measured.")
FIGURES_NOTE = ("The talk's three figures (Radeon HD 5870, 1024x768) beside ours: the range of fps "
                "over the measured entries (GPU frame time), with the slowest and fastest entry; "
                "rays cast per second and blocker triangles inserted into the grid per second "
                "(the `rays_per_s` and `triangles_per_s` bench counts), the best and the median "
                "entry (the lower of the middle two where the count is even), each with its ratio "
                "to the talk's figure; each entry named by scene, extent and the knobs it sets.")
TABLE_NOTE = ("One row per entry: fps from the GPU frame time; GPU ms of each pass (G-buffer, the "
              "RSM, the grid build: blocker triangles into the cells' lists, indirect: the RSM "
              "gather, rays: their walk through the grid, composite); rays and blocker triangles "
              "inserted per second; list length over the occupied cells, mean / max; nodes "
              "dropped: list nodes that did not fit the node pool (DROPPED: those triangles are "
              "missing from their cells, so rays pass where they should be blocked); memory, "
              "every purpose. FAILED: the entry could not run.")
HIST_NOTE = ("Cells by the length of their list, in power-of-two buckets (2-3: two or three "
             "triangles), for one entry a scene: the one at the suite's defaults where there is "
             "one, else a still one (no `animate`) with the fewest knobs set. A bucket past the "
             "entry's longest list is 0; `---`: not measured.")


def chosen_runs(runs):
    """[(device, the one results file its section is made from)], devices in the order given."""
    out = []
    for d in devices(runs):
        held = [run for run in runs if run.device == d and shadow_rows(run)]
        if held:
            out.append((d, choose(held, SUITE)))
    return out


def fps_text(v):
    return f"{v:.{0 if v >= 100 else 1 if v >= 10 else 2}f}"


def ratio_text(v):
    """A ratio to the talk's figure: two significant figures below 1 (x0.0022), else fps_text."""
    return f"{v:.2g}" if v < 1 else fps_text(v)


def dropped(r):
    return r.value("nodes_dropped") or 0


def where(r):
    """An entry's scene, extent and knobs, as a figure names it."""
    text = f"{r['scene']} {r['extent']}" + (f" {r.knob_text}" if r["knobs"] else "")
    return text + (", nodes dropped" if dropped(r) else "")


def fps_cell(rows):
    got = sorted(((frame_fps(r), r) for r in rows if frame_fps(r)), key=lambda p: p[0])
    if not got:
        return MISSING
    (lo, slow), (hi, fast) = got[0], got[-1]
    failed = sum(r.failed for r in rows)
    return mark(f"{fps_text(lo)}-{fps_text(hi)} fps (slowest {where(slow)}; fastest "
                f"{where(fast)}; {len(got)} entries" + (f", {failed} failed" if failed else "")
                + ")", slow)


def rate_cell(rows, key, talk):
    got = sorted(((r.value(key), r) for r in rows if r.value(key) is not None),
                 key=lambda p: p[0])
    if not got:
        return MISSING
    (best, b), (median, m) = got[-1], got[(len(got) - 1) // 2]
    return mark(f"best {si(best)}/s (x{ratio_text(best / talk)}; {where(b)}), median "
                f"{si(median)}/s (x{ratio_text(median / talk)}; {where(m)}) of {len(got)}", b)


def figures_table(chosen):
    header = ["figure", TALK_SOURCE] + [d for d, _ in chosen]
    per = [shadow_rows(run) for _, run in chosen]
    rows = [["frames per second", f"{TALK_FPS[0]}-{TALK_FPS[1]} fps"] +
            [fps_cell(rs) for rs in per],
            ["rays per second", f"{si(TALK_RAYS)}/s"] +
            [rate_cell(rs, "rays_per_s", TALK_RAYS) for rs in per],
            ["blocker triangles inserted per second", f"{si(TALK_TRIANGLES)}/s"] +
            [rate_cell(rs, "triangles_per_s", TALK_TRIANGLES) for rs in per]]
    return Table(header, rows, align=["left"] * len(header), note=FIGURES_NOTE)


def failed_text(r):
    return "FAILED: " + str(r.get("error_message") or "error")[:80]


def dropped_cell(r):
    d = r.value("nodes_dropped")
    if d is None:
        return MISSING
    if not d:
        return "0"
    return f"DROPPED {d:.0f} of {num(r.value('cell_entries'), '.0f')}"


def device_table(run):
    header = (["scene", "extent", "knobs", "fps"] + [f"{label} ms" for _, label in PASSES] +
              ["rays/s", "triangles/s", "list mean / max", "nodes dropped", "MiB"])
    rows = []
    for r in ordered(shadow_rows(run)):
        head = [r["scene"], r["extent"], r.knob_text or "defaults"]
        if r.failed:
            rows.append(head + [mark(failed_text(r), r)] + [MISSING] * (len(header) - 4))
            continue
        v = r.value
        f = frame_fps(r)
        rows.append(head + [mark(fps_text(f) if f else MISSING, r)] +
                    [num(v(f"pass_{p}_ms"), ".2f") for p, _ in PASSES] +
                    [si(v("rays_per_s")), si(v("triangles_per_s")),
                     f"{num(v('list_mean'), '.2f')} / {num(v('list_max'), '.0f')}",
                     dropped_cell(r), num(v("bytes"), ".2f", 2**-20)])
    return Table(header, rows, align=["left"] * 3 + ["right"] * (len(header) - 3),
                 note=TABLE_NOTE)


def warnings(run):
    """A sentence per entry that dropped list nodes or whose rays did not all finish: never
    hidden."""
    out = []
    for r in ordered(shadow_rows(run)):
        if dropped(r):
            out.append(f"Nodes dropped: `{r['name']}` asked for "
                       f"{num(r.value('cell_entries'), '.0f')} list nodes and the pool held "
                       f"{num(r.value('node_capacity'), '.0f')}: {dropped(r):.0f} dropped, so its "
                       f"grid misses triangles and its blocked light is too little.")
        if r.value("pixels_unfinished"):
            out.append(f"Rays cut short: `{r['name']}`: the rays of "
                       f"{r.value('pixels_unfinished'):.0f} pixels did not all finish (a loop "
                       f"ended before its own exits, as llvmpipe's limit of 65535 loop iterations "
                       f"an invocation ends them), so their blocked light is not trusted.")
    return out


def buckets(r):
    """{lower bound: cells} of an entry's list-length histogram (list_hist_B: lengths B..2B-1)."""
    out = {}
    for k in r:
        m = re.fullmatch(r"list_hist_(\d+)", k)
        if m and r.value(k) is not None:
            out[int(m.group(1))] = r.value(k)
    return out


def bucket_label(b):
    return str(b) if b < 2 else f"{b}-{2 * b - 1}"


def histogram_rows(run):
    """The entry whose histogram stands for each scene (HIST_NOTE), scenes in natural order."""
    by_scene = {}
    for r in shadow_rows(run):
        if not r.failed and buckets(r):
            by_scene.setdefault(r["scene"], []).append(r)
    return [min(rs, key=lambda r: ("animate" in r["knobs"], len(r["knobs"]), natural(r["name"])))
            for _, rs in sorted(by_scene.items(), key=lambda kv: natural(kv[0]))]


def bucket_cell(r, b):
    v = buckets(r).get(b)
    if v is not None:
        return f"{v:.0f}"
    longest = r.value("list_max")
    return "0" if longest is not None and longest < b else MISSING


def histogram_table(run):
    chosen = histogram_rows(run)
    if not chosen:
        return None
    bs = sorted({b for r in chosen for b in buckets(r)})
    header = (["scene", "entry", "grid", "cells", "occupied"] +
              [f"length {bucket_label(b)}" for b in bs])
    rows = [[r["scene"], f"{r['extent']} {r.knob_text or 'defaults'}",
             num(r.value("grid"), ".0f"), num(r.value("cells"), ".0f"),
             num(r.value("cells_occupied"), ".0f")] + [bucket_cell(r, b) for b in bs]
            for r in chosen]
    return Table(header, rows, align=["left"] * 2 + ["right"] * (len(header) - 2),
                 note=HIST_NOTE)


def views(run, out_dir):
    """[(entry, [(view label, file beside the report)])] of the entries whose artifacts hold the
    four views, the files copied under shadowing/."""
    if not run.artifacts:
        return []
    entries = run.artifacts["manifest"].get("entries", {})
    out = []
    for r in ordered(shadow_rows(run)):
        given = (entries.get(r["name"]) or {}).get("views") or {}
        shown = []
        for key, label in VIEWS:
            path = os.path.join(run.artifacts["dir"], str(given.get(key, "")))
            if given.get(key) and os.path.isfile(path):
                dest = f"shadowing/{run.tag}-{slug(r['name'])}-{key}{os.path.splitext(path)[1]}"
                os.makedirs(os.path.join(out_dir, "shadowing"), exist_ok=True)
                shutil.copyfile(path, os.path.join(out_dir, dest))
                shown.append((label, dest))
        if shown:
            out.append((r["name"], shown))
    return out


class DeviceSection:
    def __init__(self, device, run, out_dir):
        self.title = f"{device}, {source(run)}"
        self.table, self.warnings = device_table(run), warnings(run)
        self.histogram = histogram_table(run)
        self.charts = [c for c in (fps_grid_chart(run, out_dir), rays_chart(run, out_dir)) if c]
        self.views = views(run, out_dir)


def section(runs, out_dir):
    """{"figures": the talk's figures beside ours or None, "devices": [DeviceSection]}."""
    chosen = chosen_runs(runs)
    return {"figures": figures_table(chosen) if chosen else None,
            "devices": [DeviceSection(d, run, out_dir) for d, run in chosen]}


def every_table(run):
    """The Every entry table of a file's shadow entries: the counters the section leaves out."""
    header = ["entry", "GPU ms per pass", "frame ms", "CPU ms", "rays cast / blocked",
              "triangle tests", "cells visited", "triangles / blockers / inserted",
              "list nodes asked / pool / dropped", "cells occupied", "memory MiB by purpose"]
    rows = []
    for r in sorted(shadow_rows(run), key=lambda r: r["name"]):
        if r.failed:
            rows.append([mark(r["name"], r), failed_text(r)] + [MISSING] * (len(header) - 2))
            continue
        v = r.value
        purposes = ", ".join(f"{k[6:]} {v(k) / 2**20:.2f}" for k in sorted(r)
                             if k.startswith("bytes_") and v(k) is not None) or MISSING
        rows.append([mark(r["name"], r),
                     ", ".join(f"{k} {t:.2f}" for k, t in r.passes_ms().items()) or MISSING,
                     num(v("gpu_ms"), ".3f"), num(v("cpu_ms"), ".3f"),
                     f"{num(v('rays_cast'), '.0f')} / {num(v('rays_blocked'), '.0f')}",
                     num(v("tri_tests"), ".0f"), num(v("cells_visited"), ".0f"),
                     " / ".join(num(v(k), ".0f") for k in
                                ("triangles", "blocker_triangles", "triangles_inserted")),
                     " / ".join(num(v(k), ".0f") for k in
                                ("cell_entries", "node_capacity", "nodes_dropped")),
                     f"{num(v('cells_occupied'), '.0f')} of {num(v('cells'), '.0f')}",
                     purposes])
    return Table(header, rows, align=["left", "left"] + ["right"] * (len(header) - 3) + ["left"])


def markdown(s):
    """The section's Markdown lines."""
    out = ["## Indirect shadowing\n", INTRO + "\n"]
    if s["figures"] is None:
        return out + ["No `shadowing` suite results given.\n"]
    out += ["### The talk's figures beside ours\n", s["figures"].note + "\n",
            s["figures"].markdown()]
    for d in s["devices"]:
        out += [f"### {d.title}\n"] + [f"**{w}**\n" for w in d.warnings]
        out += [d.table.note + "\n", d.table.markdown()]
        if d.histogram is not None:
            out += ["#### List lengths\n", d.histogram.note + "\n", d.histogram.markdown()]
        for c in d.charts:
            out.append(f"![{c.title}]({c.png})\n\n{c.caption} ([SVG]({c.svg}))\n")
        if d.views:
            out.append("#### Images\n")
            out.append("Each entry: " + "; ".join(label for _, label in VIEWS) + ".\n")
            out += [f"- `{name}`: " + " ".join(f"![{label}]({f})" for label, f in shown)
                    for name, shown in d.views] + [""]
    return out
