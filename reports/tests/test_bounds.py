"""Approximate methods are judged by the error bound their registration states for a scene, not
by the exact methods' 1% rule; where they state none they are not judged."""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from oitreport import data, tables  # noqa: E402


class Run:
    older = False
    context = {"oitbench_techniques": [
        {"name": "weighted-blended", "kind": "approximate",
         "error_bounds": [{"scene": "glass", "rmse": 0.02, "over": 0.2}]},
        {"name": "linked-list", "kind": "exact", "error_bounds": []}]}


def row(technique, scene, frac, rmse):
    r = data.Row({"technique": technique, "scene": scene, "frac_over_2_255": frac,
                  "rmse": rmse, "knobs": {}})
    r.run = Run()
    return r


class BoundTest(unittest.TestCase):
    def test_approximate_within_its_bound_passes_where_exact_would_fail(self):
        self.assertFalse(tables.fails(row("weighted-blended", "glass", 0.15, 0.01)))
        self.assertTrue(tables.fails(row("linked-list", "glass", 0.15, 0.01)))

    def test_approximate_past_either_bound_fails(self):
        self.assertTrue(tables.fails(row("weighted-blended", "glass", 0.25, 0.01)))
        self.assertTrue(tables.fails(row("weighted-blended", "glass", 0.15, 0.03)))

    def test_no_stated_bound_is_not_judged(self):
        self.assertFalse(tables.fails(row("weighted-blended", "dense", 0.9, 0.5)))

    def test_cell_says_fails_past_the_bound(self):
        self.assertIn("FAILS", tables.stability_cell(row("weighted-blended", "glass", 0.25, 0.01)))


if __name__ == "__main__":
    unittest.main()
