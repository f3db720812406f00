"""The report's charts (matplotlib, Agg), each written as PNG and SVG. Every function returns
the charts it drew, or none when the results hold nothing for it."""
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
from matplotlib.colors import LogNorm  # noqa: E402
from PIL import Image  # noqa: E402

from .data import TALK_SCENES, base_scene, devices  # noqa: E402
from .tables import default_row, fails, pareto_front  # noqa: E402

plt.rcParams.update({"svg.hashsalt": "oitbench", "svg.fonttype": "none", "figure.dpi": 100, "font.size": 9,
                     "axes.grid": True, "grid.alpha": 0.3})
# Deterministic files: no timestamps in PNG or SVG.
METADATA = {"png": {"Software": None}, "svg": {"Date": None, "Creator": None}}


class Chart:
    def __init__(self, key, title, caption=""):
        self.key, self.title, self.caption = key, title, caption
        self.png, self.svg = f"charts/{key}.png", f"charts/{key}.svg"


def save(fig, out_dir, chart):
    os.makedirs(os.path.join(out_dir, "charts"), exist_ok=True)
    for ext in ("png", "svg"):
        path = os.path.join(out_dir, getattr(chart, ext))
        fig.savefig(path + ".tmp", format=ext, metadata=METADATA[ext], bbox_inches="tight")
        os.replace(path + ".tmp", path)
    plt.close(fig)
    return chart


def slug(text):
    return "".join(c if c.isalnum() else "-" for c in text).strip("-").lower()


def colors(names):
    cmap = plt.get_cmap("tab10")
    return {n: cmap(i % 10) for i, n in enumerate(sorted(names))}


def spans_decades(values):
    v = [x for x in values if x and x > 0]
    return len(v) > 1 and max(v) / min(v) >= 10


def speed_accuracy(runs, out_dir):
    """Per device and scene: frame time against error, one point per technique and knob value,
    the Pareto front drawn (fraction of pixels over 2/255, and RMSE)."""
    charts = []
    for run in runs:
        if run.suite != "knobs":
            continue
        for scene in sorted({r["scene"] for r in run.rows}):
            rows = [r for r in run.rows if r["scene"] == scene and not r.failed and r.get("gpu_ms")]
            if len(rows) < 2:
                continue
            chart = Chart(f"pareto-{slug(run.device)}-{slug(scene)}",
                          f"Speed against accuracy: {scene}, {run.device}",
                          "Each point a technique at one knob value; the line joins the Pareto "
                          "front (nothing else is both faster and more exact).")
            fig, axes = plt.subplots(1, 2, figsize=(12, 4.8))
            col = colors({r["technique"] for r in rows})
            for ax, key, label in ((axes[0], "frac_over_2_255", "pixels off by over 2/255 (fraction)"),
                                   (axes[1], "rmse", "RMSE against the reference (0..1)")):
                pts = [(r["gpu_ms"], r.get(key, 0.0)) for r in rows]
                for tech in sorted(col):
                    sel = [(p, r) for p, r in zip(pts, rows) if r["technique"] == tech]
                    ax.scatter([p[0] for p, _ in sel], [p[1] for p, _ in sel], color=col[tech],
                               label=tech, s=22, zorder=3)
                    for p, r in sel:
                        if r["knobs"]:
                            ax.annotate(r.knob_text.split("=")[-1], p, fontsize=6,
                                        xytext=(3, 2), textcoords="offset points")
                front = [pts[i] for i in pareto_front(pts)]
                ax.plot([p[0] for p in front], [p[1] for p in front], color="black", lw=1,
                        ls="--", label="Pareto front", zorder=2)
                ax.set_xscale("log")
                ax.set_yscale("symlog", linthresh=1e-4)
                ax.set_ylim(bottom=0)
                ax.set_xlabel("GPU frame time (ms, log)")
                ax.set_ylabel(label + ", symlog")
            axes[0].legend(fontsize=7, loc="best")
            fig.suptitle(chart.title)
            charts.append(save(fig, out_dir, chart))
    return charts


def layers(runs, out_dir):
    """Per scene: transparent depth complexity per pixel as a heat map and a histogram."""
    charts, seen = [], set()
    for run in runs:
        if not run.artifacts:
            continue
        for key, s in sorted(run.artifacts["manifest"]["scenes"].items()):
            scene = key.rsplit("/", 1)[0]
            if scene in seen:
                continue
            seen.add(scene)
            counts = np.array(Image.open(os.path.join(run.artifacts["dir"], s["complexity"])),
                              dtype=np.int64)
            hist = s.get("histogram") or np.bincount(counts.ravel()).tolist()
            chart = Chart(f"layers-{slug(scene)}", f"Layers: {scene}",
                          f"Transparent fragments per pixel at {key.rsplit('/', 1)[1]} "
                          f"(max {int(counts.max())}).")
            fig, (a, b) = plt.subplots(1, 2, figsize=(12, 4.2),
                                       gridspec_kw={"width_ratios": [1.3, 1]})
            vmax = max(int(counts.max()), 1)
            norm = LogNorm(vmin=1, vmax=vmax) if vmax >= 20 else None
            shown = np.ma.masked_where(counts == 0, counts)
            im = a.imshow(shown, cmap="viridis", norm=norm, vmin=None if norm else 0,
                          vmax=None if norm else vmax, interpolation="nearest")
            a.set_title("depth complexity (empty pixels white)")
            a.set_xlabel("x (pixels)")
            a.set_ylabel("y (pixels)")
            a.grid(False)
            fig.colorbar(im, ax=a, label="fragments per pixel" + (" (log)" if norm else ""))
            depth = np.arange(len(hist))
            b.bar(depth[1:], hist[1:], width=1.0, color="tab:blue")
            b.set_yscale("log")
            b.set_xlabel("fragments per pixel (depth complexity)")
            b.set_ylabel("pixels (log)")
            b.set_title(f"histogram ({hist[0] if hist else 0} pixels empty)")
            fig.suptitle(chart.title)
            charts.append(save(fig, out_dir, chart))
    return charts


def scaling(runs, out_dir):
    """Per device: frame time against resolution and against fragment count, and memory against
    resolution, log-log, a line per technique."""
    charts = []
    for run in runs:
        if run.suite != "scaling":
            continue
        ok = [r for r in run.rows if not r.failed and r.get("gpu_ms")]
        by_res = [r for r in ok if base_scene(r["scene"]) != "layers"]
        by_frag = [r for r in ok if base_scene(r["scene"]) == "layers" and not r["knobs"]]
        if not by_res and not by_frag:
            continue
        chart = Chart(f"scaling-{slug(run.device)}", f"Scaling: {run.device}",
                      "Left: the teapot at four resolutions. Middle: screen-filling layers, 1 "
                      "to 256 fragments per pixel. Right: each technique's own memory.")
        fig, axes = plt.subplots(1, 3, figsize=(15, 4.5))
        col = colors({r["technique"] for r in ok})
        for ax, rows, x, y, xl, yl in (
                (axes[0], by_res, lambda r: r.pixels, lambda r: r["gpu_ms"],
                 "pixels (log)", "GPU frame time (ms, log)"),
                (axes[1], by_frag, lambda r: r["fragments"], lambda r: r["gpu_ms"],
                 "transparent fragments in the frame (log)", "GPU frame time (ms, log)"),
                (axes[2], by_res, lambda r: r.pixels, lambda r: r.get("bytes", 0) / 2**20,
                 "pixels (log)", "technique memory (MiB, log)")):
            for tech in sorted({r["technique"] for r in rows}):
                pts = sorted((x(r), y(r)) for r in rows if r["technique"] == tech)
                pts = [p for p in pts if p[1] > 0]
                if pts:
                    ax.plot([p[0] for p in pts], [p[1] for p in pts], marker="o", ms=3,
                            color=col[tech], label=tech)
            ax.set_xscale("log")
            ax.set_yscale("log")
            ax.set_xlabel(xl)
            ax.set_ylabel(yl)
        axes[0].set_title("frame time against resolution")
        axes[1].set_title("frame time against fragments")
        axes[2].set_title("memory against resolution")
        axes[0].legend(fontsize=7)
        fig.suptitle(chart.title)
        charts.append(save(fig, out_dir, chart))
    return charts


def stability(runs, out_dir):
    """Technique x stress scene heat map of pixels off, X where the method fails the scene."""
    charts = []
    for run in runs:
        if run.suite != "stability":
            continue
        scenes = sorted({r["scene"] for r in run.rows})
        techs = sorted({r["technique"] for r in run.rows})
        by = {(r["technique"], r["scene"]): r for r in run.rows if not r["knobs"]}
        grid = np.full((len(techs), len(scenes)), np.nan)
        for i, t in enumerate(techs):
            for j, s in enumerate(scenes):
                r = by.get((t, s))
                if r is not None and not r.failed:
                    grid[i, j] = 100 * r.get("frac_over_2_255", 0)
        chart = Chart(f"stability-{slug(run.device)}", f"Stability: {run.device}",
                      "Percent of pixels off by over 2/255; X: the method fails the scene; grey: "
                      "not run or could not run.")
        fig, ax = plt.subplots(figsize=(1.3 * len(scenes) + 3, 0.45 * len(techs) + 2))
        im = ax.imshow(np.ma.masked_invalid(grid), cmap="magma_r", vmin=0, vmax=100, aspect="auto")
        ax.set_facecolor("0.85")
        ax.set_xticks(range(len(scenes)), scenes, rotation=30, ha="right")
        ax.set_yticks(range(len(techs)), techs)
        ax.grid(False)
        for i, t in enumerate(techs):
            for j, s in enumerate(scenes):
                r = by.get((t, s))
                if r is not None and fails(r):
                    ax.text(j, i, "X", ha="center", va="center", color="tab:red", fontweight="bold")
                elif r is not None:
                    ax.text(j, i, f"{grid[i, j]:.1f}", ha="center", va="center", fontsize=7,
                            color="white" if grid[i, j] > 50 else "black")
        ax.set_xlabel("stress scene")
        ax.set_ylabel("technique")
        fig.colorbar(im, ax=ax, label="pixels off by over 2/255 (%)")
        ax.set_title(chart.title)
        charts.append(save(fig, out_dir, chart))
    return charts


def per_pass(runs, out_dir):
    """Per device and talk scene: stacked bars of GPU ms per pass for each technique."""
    charts = []
    for device in devices(runs):
        for label, scene in TALK_SCENES:
            rows = []
            for run in runs:
                if run.device == device:
                    techs = sorted({r["technique"] for r in run.rows})
                    rows = [default_row([run], device, t, scene) for t in techs]
                    rows = [r for r in rows if r]
                    if rows:
                        break
            if not rows:
                continue
            chart = Chart(f"passes-{slug(device)}-{scene}", f"GPU time per pass: {label}, {device}",
                          "Build or capture, sort and resolve, and peel passes, stacked.")
            names = []
            for r in rows:
                names += [n for n in r.passes_ms() if n not in names]
            cmap = plt.get_cmap("tab20")
            color = {n: cmap(k % 20) for k, n in enumerate(names)}
            fig, ax = plt.subplots(figsize=(11, 0.45 * len(rows) + 1.8))
            labelled = set()
            for i, r in enumerate(rows):  # each bar in its own recording order
                left = 0.0
                for n, v in r.passes_ms().items():
                    ax.barh(i, v, left=left, color=color[n],
                            label=None if n in labelled else n)
                    labelled.add(n)
                    left += v
            ax.set_yticks(range(len(rows)), [r["technique"] for r in rows])
            ax.set_xlabel("GPU time (ms)")
            ax.set_title(chart.title)
            ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.01, 1.0), title="pass")
            charts.append(save(fig, out_dir, chart))
    return charts


def gallery(runs, out_dir):
    """Per scene of the first run with images: each technique's image and its difference from
    the reference as a heat map. Returns [(scene, reference, [(entry, image, diff)])]."""
    for run in runs:
        if not run.artifacts or not run.artifacts["manifest"]["entries"]:
            continue
        m, src = run.artifacts["manifest"], run.artifacts["dir"]
        os.makedirs(os.path.join(out_dir, "gallery"), exist_ok=True)
        out = []
        for scene_key, s in sorted(m["scenes"].items()):
            ref_file = f"gallery/{os.path.basename(s['reference'])}"
            ref = np.asarray(Image.open(os.path.join(src, s["reference"])).convert("RGBA"),
                             dtype=np.float32) / 255
            Image.open(os.path.join(src, s["reference"])).save(os.path.join(out_dir, ref_file))
            items = []
            for name, e in sorted(m["entries"].items()):
                if e["scene"] != scene_key:
                    continue
                img = Image.open(os.path.join(src, e["image"])).convert("RGBA")
                img_file = f"gallery/{e['image']}"
                img.save(os.path.join(out_dir, img_file))
                diff = np.abs(np.asarray(img, dtype=np.float32) / 255 - ref).max(axis=2)
                diff_file = img_file[:-4] + ".diff.png"
                # Fixed scale: 0 black, 16/255 or more white-hot; the same in every heat map.
                plt.imsave(os.path.join(out_dir, diff_file), np.clip(diff * 255 / 16, 0, 1),
                           cmap="inferno", vmin=0, vmax=1, metadata=METADATA["png"])
                items.append((name, img_file, diff_file, float(diff.max())))
            out.append((scene_key, ref_file, items))
        return run.device, out
    return None, []


def aa_edges(runs, out_dir, samples=4):
    """Per talk scene: an edge crop of the linked list at one sample, at `samples` resolved per
    sample and per pixel, and the per-pixel minus per-sample difference (the gallery's AA view)."""
    charts = []
    for run in runs:
        if not run.artifacts:
            continue
        for label, scene in TALK_SCENES:
            names = {"1 sample": f"{scene}/linked-list/1024x768",
                     f"{samples} samples, per sample": f"{scene}/linked-list/1024x768x{samples}",
                     f"{samples} samples, per pixel":
                         f"{scene}/linked-list/per_pixel_resolve:1/1024x768x{samples}"}
            paths = {k: run.image_for(v) for k, v in names.items()}
            if not all(paths.values()):
                continue
            imgs = {k: np.asarray(Image.open(p).convert("RGB"), dtype=np.float32) / 255
                    for k, p in paths.items()}
            one, per_sample, per_pixel = imgs.values()
            # The crop: around the pixel where anti-aliasing changes the image most.
            change = np.abs(per_sample - one).max(axis=2)
            h, w = change.shape
            y, x = np.unravel_index(np.argmax(change), change.shape)
            cw, ch = 48, 36
            x0, y0 = int(np.clip(x - cw // 2, 0, w - cw)), int(np.clip(y - ch // 2, 0, h - ch))
            crop = lambda a: a[y0:y0 + ch, x0:x0 + cw]  # noqa: E731
            chart = Chart(f"aa-edges-{slug(run.device)}-{scene}",
                          f"Anti-aliasing, edge crop: {label}, {run.device}",
                          f"Linked list, {cw}x{ch} pixels at ({x0}, {y0}) of 1024x768, where "
                          f"{samples} samples change the image most; right: per pixel minus per "
                          f"sample, 16/255 or more at full scale.")
            fig, axes = plt.subplots(1, 4, figsize=(14, 3.2))
            for ax, (name, img) in zip(axes, imgs.items()):
                ax.imshow(crop(img), interpolation="nearest")
                ax.set_title(name)
            diff = np.abs(per_pixel - per_sample).max(axis=2)
            im = axes[3].imshow(crop(diff) * 255 / 16, cmap="inferno", vmin=0, vmax=1,
                                interpolation="nearest")
            axes[3].set_title(f"per pixel - per sample\n(max {255 * diff.max():.0f}/255)")
            for ax in axes:
                ax.set_xlabel("x (pixels)")
                ax.set_ylabel("y (pixels)")
                ax.grid(False)
            fig.colorbar(im, ax=axes[3], label="difference (x16/255)")
            fig.suptitle(chart.title)
            charts.append(save(fig, out_dir, chart))
        if charts:
            break
    return charts
