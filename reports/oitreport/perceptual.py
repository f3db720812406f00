"""FLIP (Andersson et al. 2020, NVlabs: a perceptual difference that weighs what a viewer notices
at a given viewing distance), computed between an entry's image and its scene's reference
wherever a results file has artifacts. It comes from the flip-evaluator package, which
scripts/setup.sh installs into build/venv (Debian has no package of it); `oitbench report` runs
with that interpreter. Without it the report says FLIP is not installed and leaves it out."""
import os

import numpy as np
from PIL import Image

try:
    import flip_evaluator
except ImportError:  # reported by available()/note(), never a silent zero
    flip_evaluator = None

_cache = {}


def available():
    return flip_evaluator is not None


def note():
    return ("FLIP: the mean of NVlabs' FLIP over the image (LDR, 67 pixels per degree: a 0.7 m "
            "view of a 24-inch 1920-wide screen), 0 identical, 1 most different."
            if available() else
            "FLIP not shown: the flip-evaluator package is not installed (scripts/setup.sh "
            "installs it into build/venv).")


def _paths(row):
    run = row.run
    if run is None or not run.artifacts:
        return None
    m = run.artifacts["manifest"]
    e = m.get("entries", {}).get(row["name"])
    scene = m.get("scenes", {}).get(e.get("scene")) if e else None
    if not scene or "reference" not in scene or "image" not in e:
        return None
    d = run.artifacts["dir"]
    return os.path.join(d, e["image"]), os.path.join(d, scene["reference"])


def _rgb(path):
    return np.asarray(Image.open(path).convert("RGB"), dtype=np.float32) / 255


def flip(row):
    """(mean FLIP, FLIP map as an HxWx3 magma image in [0, 1]) of an entry against its
    reference, or None where FLIP is not installed or the entry has no image."""
    if not available():
        return None
    paths = _paths(row)
    if paths is None or not all(os.path.isfile(p) for p in paths):
        return None
    if paths not in _cache:
        image, reference = paths
        error_map, mean, _ = flip_evaluator.evaluate(_rgb(reference), _rgb(image), "LDR")
        _cache[paths] = (float(mean), np.clip(np.asarray(error_map, dtype=np.float32), 0, 1))
    return _cache[paths]


def mean_flip(row):
    f = flip(row)
    return None if f is None else f[0]
