"""FLIP between an entry's image and its reference, from a results file's artifacts: 0 where
they are identical, more where they differ, more again where they differ more; the entries table
and the speed-against-accuracy chart take it as `flip`."""
import json
import os
import sys
import tempfile
import unittest

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from oitreport import data, perceptual  # noqa: E402

REQUIRED = os.environ.get("OITBENCH_REQUIRE_FLIP") == "1"


class Run:
    rows = []
    context = {}


@unittest.skipUnless(perceptual.available() or REQUIRED,
                     "flip-evaluator is not installed (scripts/setup.sh makes build/venv)")
class FlipTest(unittest.TestCase):
    def setUp(self):
        self.assertTrue(perceptual.available(), "scripts/setup.sh installs flip-evaluator")
        self.dir = tempfile.mkdtemp()
        rng = np.random.default_rng(1)
        ref = (rng.random((48, 64, 3)) * 255).astype(np.uint8)
        near = ref.copy()
        near[10:20, 10:20] = np.clip(near[10:20, 10:20].astype(int) + 12, 0, 255)
        far = 255 - ref
        for name, img in (("ref", ref), ("same", ref), ("near", near), ("far", far)):
            Image.fromarray(img).save(os.path.join(self.dir, name + ".png"))
        manifest = {"scenes": {"s": {"reference": "ref.png"}},
                    "entries": {n: {"image": n + ".png", "scene": "s"}
                                for n in ("same", "near", "far")}}
        with open(os.path.join(self.dir, "manifest.json"), "w") as f:
            json.dump(manifest, f)
        self.run_ = Run()
        self.run_.artifacts = {"dir": self.dir, "manifest": manifest}

    def row(self, name):
        r = data.Row({"name": name, "technique": "t", "scene": "s", "knobs": {}, "gpu_ms": 1.0})
        r.run = self.run_
        return r

    def test_identical_is_zero_and_more_difference_is_more_flip(self):
        same, near, far = (self.row(n).value("flip") for n in ("same", "near", "far"))
        self.assertEqual(same, 0.0)
        self.assertGreater(near, 0.0)
        self.assertGreater(far, near)
        mean, fmap = perceptual.flip(self.row("far"))
        self.assertEqual(fmap.shape[:2], (48, 64))

    def test_an_entry_without_an_image_has_no_flip(self):
        self.assertIsNone(self.row("missing").value("flip"))


if __name__ == "__main__":
    unittest.main()
