"""The flicker table: stable where every reshuffled frame was identical, FAILS where an exact
method changed although it lost nothing and ordered every fragment, not where it lost some or
where the method is approximate."""
import os
import sys
import tempfile
import unittest

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from oitreport import data, images, tables  # noqa: E402


class Run:
    older = False
    context = {"oitbench_techniques": [{"name": "linked-list", "kind": "exact"},
                                       {"name": "freepipe", "kind": "exact"},
                                       {"name": "stochastic", "kind": "approximate"}]}


def row(technique, scene, frac, mx, dropped=0, unordered=0):
    r = data.Row({"name": f"{scene}/{technique}/256x192", "technique": technique,
                  "scene": scene, "knobs": {}, "gpu_ms": 1.0, "flicker_fraction": frac,
                  "flicker_max": mx, "flicker_frames": 16, "dropped": dropped,
                  "unordered": unordered})
    r.run = Run()
    return r


class FlickerTest(unittest.TestCase):
    def test_cells(self):
        self.assertIn("stable", tables.flicker_cell(row("linked-list", "dense", 0.0, 0.0)))
        self.assertIn("FAILS", tables.flicker_cell(row("linked-list", "dense", 0.01, 0.1)))
        self.assertNotIn("FAILS", tables.flicker_cell(row("freepipe", "layers", 1.0, 0.2, 9)))
        self.assertNotIn("FAILS", tables.flicker_cell(row("freepipe", "layers", 1.0, 0.2, 0, 9)))
        self.assertNotIn("FAILS", tables.flicker_cell(row("stochastic", "dense", 0.2, 0.004)))

    def test_table_is_technique_by_scene(self):
        class R:
            rows = [row("linked-list", "dense", 0.0, 0.0), row("stochastic", "teapot", 0.1, 0.004)]
        t = tables.flicker_table(R())
        self.assertEqual(t.header, ["technique", "dense", "teapot"])
        self.assertEqual([r[0] for r in t.rows], ["linked-list", "stochastic"])
        self.assertTrue(tables.flickers(R()))


class StripTest(unittest.TestCase):
    def test_the_worst_entry_of_each_technique_gets_a_strip(self):
        d = tempfile.mkdtemp()
        frames = []
        for i in range(3):
            img = np.zeros((12, 16, 4), np.uint8)
            img[..., 3] = 255
            img[2:6, 2:6, 0] = 40 * i  # a patch that changes
            name = f"f{i}.png"
            Image.fromarray(img).save(os.path.join(d, name))
            frames.append({"frame": i, "image": name})
        calm, worst = row("freepipe", "dense", 0.01, 0.1, 3), row("freepipe", "layers", 0.5, 0.3, 9)
        run = Run()
        run.rows, run.tag, run.device, run.name = [calm, worst], "t", "dev", "t.json"
        run.artifacts = {"dir": d, "manifest": {"scenes": {}, "entries": {
            calm["name"]: {"image": "f0.png", "scene": "s", "frames": frames},
            worst["name"]: {"image": "f0.png", "scene": "s", "frames": frames}}}}
        for r in run.rows:
            r.run = run
        out = tempfile.mkdtemp()
        charts = images.flicker_strips([run], out)
        self.assertEqual(len(charts), 1)
        self.assertIn("layers", charts[0].title)
        self.assertTrue(os.path.isfile(os.path.join(out, charts[0].png)))


class PathTest(unittest.TestCase):
    def test_path_table_takes_the_orbit_entries(self):
        r = row("linked-list", "teapot", None, None)
        r["knobs"] = {"orbit": 8}
        r.update({"path_flicker_mean": 0.0, "path_flicker_p99": 0.0, "path_flicker_over": 0.0,
                  "path_frames": 16})

        class R:
            rows = [r, row("linked-list", "dense", 0.0, 0.0)]
        t = tables.path_table(R())
        self.assertEqual(t.header, ["technique", "teapot"])
        self.assertIn("0.00% px", t.rows[0][1])
        self.assertEqual(tables.flicker_table(R()).header, ["technique", "dense"])


if __name__ == "__main__":
    unittest.main()
