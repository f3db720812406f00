"""The shadowing section's charts: fps against grid resolution, rays per second against
triangles, one of each per device."""
from .charts import Chart, colors, from_run, of_run, plt, save, spans_decades
from .shadowing_rows import TALK_RAYS, frame_fps, ordered, shadow_rows, si


def grid_of(r):
    g = r.value("grid")
    return g if g is not None else r["knobs"].get("grid")


def grid_lines(run):
    """{line label: [(grid, fps)]} of entries that differ only in `grid` (two grids or more),
    and the names of the failed entries left out."""
    groups, failed = {}, []
    for r in ordered(shadow_rows(run)):
        rest = ",".join(f"{k}={v}" for k, v in r["knobs"].items() if k != "grid")
        label = f"{r['scene']} {r['extent']}" + (f" {rest}" if rest else "")
        if r.failed or not frame_fps(r) or not isinstance(grid_of(r), (int, float)):
            failed.append(r["name"])
            continue
        groups.setdefault(label, []).append((grid_of(r), frame_fps(r)))
    lines = {k: sorted(v) for k, v in groups.items() if len({g for g, _ in v}) > 1}
    return lines, failed


def fps_grid_chart(run, out_dir):
    lines, failed = grid_lines(run)
    if not lines:
        return None
    chart = Chart(f"shadow-grid-{run.tag}",
                  f"Indirect shadowing: fps against grid, {run.device}{of_run(run)}",
                  "A line per scene, extent and other knobs, over the entries that differ only "
                  "in `grid` (cells per side)." +
                  (" Left out, failed or not measured: " + ", ".join(f"`{n}`" for n in failed) +
                   "." if failed else "") + from_run(run))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    col = colors(lines)
    for label, pts in sorted(lines.items()):
        ax.plot([g for g, _ in pts], [f for _, f in pts], marker="o", ms=3, color=col[label],
                label=label)
    ax.set_xscale("log", base=2)
    grids = sorted({g for pts in lines.values() for g, _ in pts})
    ax.set_xticks(grids, [f"{g:.0f}" for g in grids])
    ax.minorticks_off()
    if spans_decades([f for pts in lines.values() for _, f in pts]):
        ax.set_yscale("log")
    return finish(fig, ax, chart, out_dir, "grid: cells per side (log2)", "fps (GPU frame time)")


def finish(fig, ax, chart, out_dir, xlabel, ylabel):
    """Both charts' labels, legend and title, then the files."""
    ax.set_xlabel(xlabel)
    ax.set_ylabel(ylabel)
    ax.legend(fontsize=7, loc="best")
    fig.suptitle(chart.title, fontsize=9)
    return save(fig, out_dir, chart)


def rays_chart(run, out_dir):
    pts = [(r.value("triangles"), r.value("rays_per_s"), r) for r in shadow_rows(run)]
    pts = [p for p in pts if p[0] and p[1]]
    if not pts:
        return None
    chart = Chart(f"shadow-rays-{run.tag}",
                  f"Indirect shadowing: rays per second against triangles, {run.device}"
                  f"{of_run(run)}",
                  "Each point an entry, labelled with its grid (cells per side): rays cast per "
                  "second against the triangles of its scene; the dashed line the talk's "
                  f"{si(TALK_RAYS)}/s. Failed entries left out." +
                  from_run(run))
    fig, ax = plt.subplots(figsize=(7, 4.5))
    col = colors({r["scene"] for _, _, r in pts})
    for scene in sorted(col):
        sel = [(x, y, r) for x, y, r in pts if r["scene"] == scene]
        ax.scatter([x for x, _, _ in sel], [y for _, y, _ in sel], color=col[scene], label=scene,
                   s=20)
        for x, y, r in sel:
            if grid_of(r) is not None:
                ax.annotate(f"{grid_of(r):.0f}", (x, y), fontsize=6, xytext=(3, 2),
                            textcoords="offset points")
    ax.axhline(TALK_RAYS, color="black", lw=1, ls="--", label="talk (Radeon HD 5870)")
    if spans_decades([x for x, _, _ in pts]):
        ax.set_xscale("log")
    if spans_decades([y for _, y, _ in pts] + [TALK_RAYS]):
        ax.set_yscale("log")
    return finish(fig, ax, chart, out_dir, "triangles in the scene", "rays per second")
