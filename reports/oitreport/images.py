"""The report's views of the images `oitbench bench --artifacts` writes beside a results file:
the layers charts, the gallery and the anti-aliasing edge crops. Each from one results file."""
import os

import numpy as np
from matplotlib.colors import LogNorm
from PIL import Image

from . import perceptual
from .charts import METADATA, Chart, from_run, of_run, plt, save
from .data import TALK_SCENES, slug


def layers(runs, out_dir):
    """Per scene: transparent depth complexity per pixel as a heat map and a histogram."""
    charts, seen = [], set()
    for run in runs:
        if not run.artifacts:
            continue
        for key, s in sorted(run.artifacts["manifest"].get("scenes", {}).items()):
            scene = key.rsplit("/", 1)[0]
            if scene in seen or "complexity" not in s:
                continue
            seen.add(scene)
            counts = np.array(Image.open(os.path.join(run.artifacts["dir"], s["complexity"])),
                              dtype=np.int64)
            hist = s.get("histogram") or np.bincount(counts.ravel()).tolist()
            chart = Chart(f"layers-{slug(scene)}", f"Layers: {scene}{of_run(run)}",
                          f"Transparent fragments per pixel at {key.rsplit('/', 1)[1]} "
                          f"(max {int(counts.max())})." + from_run(run))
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


def gallery(runs, out_dir):
    """Per scene of the first run with images: each technique's image, its difference from the
    reference as a heat map and its FLIP map (perceptual.py). Returns (the run, [(scene,
    reference, [(entry, image, diff, max difference, FLIP map or None, mean FLIP or None)])]),
    or (None, []) when no run has images."""
    for run in runs:
        m = run.artifacts["manifest"] if run.artifacts else {}
        if not m.get("entries") or not m.get("scenes"):
            continue
        src = run.artifacts["dir"]
        os.makedirs(os.path.join(out_dir, "gallery"), exist_ok=True)
        out = []
        for scene_key, s in sorted(m["scenes"].items()):
            ref_file = f"gallery/{os.path.basename(s['reference'])}"
            ref = np.asarray(Image.open(os.path.join(src, s["reference"])).convert("RGBA"),
                             dtype=np.float32) / 255
            Image.open(os.path.join(src, s["reference"])).save(os.path.join(out_dir, ref_file))
            items = []
            for name, e in sorted(m["entries"].items()):
                if e.get("scene") != scene_key or "views" in e:  # views: indirect shadowing's
                    continue
                img = Image.open(os.path.join(src, e["image"])).convert("RGBA")
                img_file = f"gallery/{e['image']}"
                img.save(os.path.join(out_dir, img_file))
                diff = np.abs(np.asarray(img, dtype=np.float32) / 255 - ref).max(axis=2)
                diff_file = img_file[:-4] + ".diff.png"
                # Fixed scale: 0 black, 16/255 or more white-hot; the same in every heat map.
                plt.imsave(os.path.join(out_dir, diff_file), np.clip(diff * 255 / 16, 0, 1),
                           cmap="inferno", vmin=0, vmax=1, metadata=METADATA["png"])
                flip_file, flip_mean = None, None
                row = next((r for r in run.rows if r["name"] == name), None)
                f = perceptual.flip(row) if row is not None else None
                if f is not None:
                    flip_mean, flip_map = f
                    flip_file = img_file[:-4] + ".flip.png"
                    Image.fromarray((flip_map[..., :3] * 255).astype(np.uint8)).save(
                        os.path.join(out_dir, flip_file))
                items.append((name, img_file, diff_file, float(diff.max()), flip_file,
                              flip_mean))
            out.append((scene_key, ref_file, items))
        return run, out
    return None, []


def flicker_strips(runs, out_dir):
    """Per technique of a temporal results file with artifacts: its entry that flickers most,
    as a strip of the frames bench kept (the first and those that differ from it the most) and
    the per-pixel span of a channel over them (heat map, 16/255 or more at full scale)."""
    charts = []
    for run in runs:
        if not run.artifacts:
            continue
        entries = run.artifacts["manifest"].get("entries", {})
        worst = {}
        for r in run.rows:
            frac = r.value("flicker_fraction")
            e = entries.get(r["name"])
            if frac and e and e.get("frames"):
                if r["technique"] not in worst or frac > worst[r["technique"]].value(
                        "flicker_fraction"):
                    worst[r["technique"]] = r
        for tech, r in sorted(worst.items()):
            frames = entries[r["name"]]["frames"]
            imgs = [np.asarray(Image.open(os.path.join(run.artifacts["dir"], f["image"]))
                               .convert("RGBA"), dtype=np.int16) for f in frames]
            span = (np.max(imgs, axis=0) - np.min(imgs, axis=0)).max(axis=2)
            chart = Chart(f"flicker-strip-{run.tag}-{slug(r['name'])}",
                          f"Flicker, {r.label} on {r['scene']}, {run.device}{of_run(run)}",
                          f"The frames of a still camera that differ most from the first "
                          f"(reshuffled draws; {100 * r.value('flicker_fraction'):.2f}% of "
                          f"pixels change over the run), and the span of each pixel over "
                          f"them (x16/255)." + from_run(run))
            fig, axes = plt.subplots(1, len(imgs) + 1, figsize=(3 * (len(imgs) + 1), 2.6))
            for ax, img, f in zip(axes, imgs, frames):
                ax.imshow(img.astype(np.uint8))
                ax.set_title(f"frame {f['frame']}", fontsize=8)
            axes[-1].imshow(np.clip(span * 16 / 255, 0, 1), cmap="inferno", vmin=0, vmax=1)
            axes[-1].set_title(f"span (max {span.max():.0f}/255)", fontsize=8)
            for ax in axes:
                ax.axis("off")
            fig.suptitle(chart.title, fontsize=9)
            charts.append(save(fig, out_dir, chart))
    return charts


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
            chart = Chart(f"aa-edges-{run.tag}-{scene}",
                          f"Anti-aliasing, edge crop: {label}, {run.device}{of_run(run)}",
                          f"Linked list, {cw}x{ch} pixels at ({x0}, {y0}) of 1024x768, where "
                          f"{samples} samples change the image most; right: per pixel minus per "
                          f"sample, 16/255 or more at full scale." + from_run(run))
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
