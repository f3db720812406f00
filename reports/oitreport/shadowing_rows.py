"""The shadowing workload's entries in a results file, shared by its section and its charts."""
from .cells import MISSING
from .tables import natural

TECHNIQUE, SUITE = "shadow", "shadowing"
TALK_FPS, TALK_RAYS, TALK_TRIANGLES = (60, 200), 300e6, 300e3


def shadow_rows(run):
    return [r for r in run.rows if r["technique"] == TECHNIQUE]


def ordered(rows):
    return sorted(rows, key=lambda r: (natural(r["scene"]), natural(r["extent"]),
                                       natural(r.knob_text)))


def frame_fps(r):
    """fps of a measured entry (its counter, else from its GPU frame time); None if failed."""
    if r.value("fps"):
        return r.value("fps")
    ms = r.value("gpu_ms")
    return 1000.0 / ms if ms else None


def si(v):
    """300e6 -> '300M': three significant figures and a metric prefix."""
    if v is None:
        return MISSING
    for scale, prefix in ((1e12, "T"), (1e9, "G"), (1e6, "M"), (1e3, "K")):
        if abs(v) >= scale:
            return f"{v / scale:.3g}{prefix}"
    return f"{v:.3g}"
