"""The history report: a table of detected changes, newest first, and a trend chart per entry
(a panel per metric family: frame, passes, CPU, error, memory) with its change points marked;
history.md and a self-contained history.html (charts beside it, as the main report has them)."""
import html
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402

from oitreport.data import slug  # noqa: E402

from .changes import FAMILIES, family  # noqa: E402

plt.rcParams.update({"svg.hashsalt": "oitbench", "svg.fonttype": "none", "figure.dpi": 100,
                     "font.size": 8, "axes.grid": True, "grid.alpha": 0.3})
METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}
HEADER = ["first run after", "last run before", "suite", "entry", "device", "metric", "before",
          "after", "ratio", "p"]
UNITS = {"frame": "ms", "passes": "ms", "cpu": "ms", "instructions": "per frame",
         "error": "RMSE", "memory": "bytes"}


def short(revision):
    if not revision:
        return "?"
    dirty = revision.endswith("-dirty")
    return revision.removesuffix("-dirty")[:8] + ("-dirty" if dirty else "")


def point_label(run):
    return f"{short(run['revision'])} ({(run['commit_date'] or '')[:10]})"


def all_changes(series):
    """(series, change) of every change, newest first (by the first run after it)."""
    out = [(s, c) for s in series for c in s.changes]
    out.sort(key=lambda sc: (sc[1].first["commit_date"] or "", sc[1].first["run_date"] or ""),
             reverse=True)
    return out


def change_rows(series):
    rows = []
    for s, c in all_changes(series):
        rows.append([point_label(c.first), point_label(c.last_before), s.suite, s.entry,
                     s.device, s.metric, f"{c.before:.4g}", f"{c.after:.4g}", f"x{c.ratio:.3f}",
                     f"{c.probability:.3f}"])
    return rows


def trend_chart(group, out_dir):
    """One entry's series (its metrics), a panel per family; returns the chart's file stem."""
    suite, entry, device = group[0].suite, group[0].entry, group[0].device
    fams = [f for f in FAMILIES if any(family(s.metric) == f for s in group)]
    fig, axes = plt.subplots(len(fams), 1, figsize=(8, 1.9 * len(fams)), sharex=True,
                             squeeze=False)
    runs = sorted({p.run["id"]: p.run for s in group for p in s.points}.values(),
                  key=lambda r: (r["commit_date"] or "", r["run_date"] or "", r["id"]))
    where = {r["id"]: i for i, r in enumerate(runs)}
    for ax, fam in zip(axes[:, 0], fams):
        for s in (s for s in group if family(s.metric) == fam):
            xs = [where[p.run["id"]] for p in s.points]
            line, = ax.plot(xs, [p.value for p in s.points], marker=".", lw=1,
                            label=s.metric.removeprefix("pass_").removesuffix("_ms"))
            for i, p in enumerate(s.points):  # each repetition, faint
                ax.plot([xs[i]] * len(p.values), p.values, ".", ms=2, color=line.get_color(),
                        alpha=0.4)
            for c in s.changes:
                ax.axvline(xs[c.index] - 0.5, color="red", lw=1, ls="--")
        ax.set_ylabel(f"{fam} ({UNITS[fam]})")
        if fam == "passes":
            ax.legend(fontsize=6, ncol=4, loc="upper left")
    axes[-1, 0].set_xticks(range(len(runs)))
    axes[-1, 0].set_xticklabels([point_label(r) + ("*" if r["dirty"] else "") for r in runs],
                                rotation=70, fontsize=6)
    axes[0, 0].set_title(f"{entry} ({suite}, {device})", fontsize=9)
    stem = slug(f"{suite}-{device}-{entry}")[:150]  # file names stay under the usual limits
    os.makedirs(os.path.join(out_dir, "charts"), exist_ok=True)
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, "charts", f"{stem}.{ext}")
        fig.savefig(path + ".tmp", format=ext, metadata=METADATA[ext], bbox_inches="tight")
        os.replace(path + ".tmp", path)
    plt.close(fig)
    return stem


def by_entry(series):
    groups = {}
    for s in series:
        groups.setdefault((s.suite, s.entry, s.device), []).append(s)
    return groups


def summary(series):
    runs = {p.run["id"]: p.run for s in series for p in s.points}
    dirty = sum(r["dirty"] for r in runs.values())
    n = sum(len(s.changes) for s in series)
    return (f"{len(runs)} runs ({dirty} at a dirty revision, placed at their commit and marked *), "
            f"{len(by_entry(series))} entries, {len(series)} series; {n} changes found by "
            "E-Divisive means (p < 0.01 in its permutation test; `p` below is the energy "
            "statistic's permutation probability that the two sides are one distribution). "
            "`before` and `after` are the medians of the runs between the neighbouring changes.")


def write(series, out_dir, every=False):
    os.makedirs(out_dir, exist_ok=True)
    charts = []
    for key, group in sorted(by_entry(series).items()):
        if every or any(s.changes for s in group):
            charts.append((key, trend_chart(group, out_dir)))
    rows = change_rows(series)
    md = ["# oitbench history\n", summary(series) + "\n", "## Changes, newest first\n",
          "| " + " | ".join(HEADER) + " |", "|" + "---|" * len(HEADER)]
    md += ["| " + " | ".join(r) + " |" for r in rows] or ["| " + " | ".join(["---"] * 10) + " |"]
    md.append("\n## Trends\n")
    for (suite, entry, device), stem in charts:
        md.append(f"### {entry} ({suite}, {device})\n\n![{entry}](charts/{stem}.png)\n")
    body = [f"<p>{html.escape(summary(series))}</p>", "<h2>Changes, newest first</h2>",
            "<table><tr>" + "".join(f"<th>{h}</th>" for h in HEADER) + "</tr>"]
    body += ["<tr>" + "".join(f"<td>{html.escape(c)}</td>" for c in r) + "</tr>" for r in rows]
    body.append("</table><h2>Trends</h2>")
    for (suite, entry, device), stem in charts:
        body.append(f"<figure><img class='chart' src='charts/{stem}.svg' "
                    f"alt='{html.escape(entry)}'>"
                    f"<figcaption>{html.escape(entry)} ({html.escape(suite)}, "
                    f"{html.escape(device)}; <a href='charts/{stem}.png'>PNG</a>)</figcaption>"
                    "</figure>")
    page = ("<!DOCTYPE html><html lang='en'><head><meta charset='utf-8'><title>oitbench history"
            "</title><style>body{font-family:sans-serif;margin:2em auto;max-width:1400px;"
            "color:#222;padding:0 1em}table{border-collapse:collapse;font-size:0.85em}"
            "th,td{border:1px solid #ccc;padding:0.25em 0.5em}th{background:#f0f0f0}"
            "img.chart{max-width:100%;border:1px solid #eee}figcaption{font-size:0.85em;"
            "color:#555}</style></head><body><h1>oitbench history</h1>" + "\n".join(body) +
            "</body></html>\n")
    for name, text in (("history.md", "\n".join(md) + "\n"), ("history.html", page)):
        path = os.path.join(out_dir, name)
        with open(path + ".tmp", "w") as f:
            f.write(text)
        os.replace(path + ".tmp", path)
