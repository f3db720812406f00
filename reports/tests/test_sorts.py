"""The resolve sorts table: one row per scene, extent, technique and other knobs that ran under
two or more sorts, the default network found where the entry names no sort, the ratio from the
resolve pass, and nothing made up where an entry is missing or failed."""
import os
import sys
import unittest

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))

from oitreport import data, sorts  # noqa: E402

SORT = {"name": "sort", "default": 0, "names": {"network": 0, "register": 1, "binned": 2}}
K = {"name": "k", "default": 16}


class Run:
    older = False
    context = {"oitbench_techniques": [
        {"name": "freepipe", "kind": "exact", "knobs": [K, SORT], "passes": ["build", "resolve"]},
        {"name": "weighted-blended", "kind": "approximate", "knobs": []}]}

    def __init__(self, rows):
        self.rows = rows
        for r in rows:
            r.run = self


def row(knobs, resolve, frame, technique="freepipe", error=None):
    r = data.Row({"name": "x", "technique": technique, "scene": "teapot", "extent": "256x192",
                  "knobs": knobs, "gpu_ms": frame, "pass_build_ms": frame - resolve,
                  "pass_resolve_ms": resolve})
    if error:
        r["error_occurred"], r["error_message"] = True, error
    return r


class SortsTest(unittest.TestCase):
    def test_rows_group_the_sorts_of_one_entry(self):
        run = Run([row({}, 40.0, 50.0), row({"sort": "register"}, 80.0, 90.0),
                   row({"sort": "binned"}, 10.0, 20.0), row({"k": 64}, 30.0, 35.0),
                   row({}, 1.0, 2.0, technique="weighted-blended")])
        t = sorts.sort_table(run)
        self.assertEqual(len(t.rows), 1)  # k=64 ran one sort only; blending has no sort
        self.assertEqual(t.rows[0][:3], ["teapot", "256x192", "freepipe"])
        self.assertEqual(t.rows[0][3:], ["40.00 / 50.00", "80.00 / 90.00", "10.00 / 20.00",
                                         "x4.0"])

    def test_other_knobs_name_the_row_and_failures_are_not_numbers(self):
        run = Run([row({"k": 64}, 30.0, 35.0),
                   row({"k": 64, "sort": "binned"}, 0.0, 0.0, error="not supported at 4")])
        t = sorts.sort_table(run)
        self.assertEqual(t.rows[0][2], "freepipe k=64")
        self.assertEqual(t.rows[0][3:], ["30.00 / 35.00", "---", "unsupported", "---"])

    def test_rows_in_natural_order_of_the_scene(self):
        rows = []
        for n in (16, 4):
            for knobs in ({}, {"sort": "binned"}):
                r = row(knobs, 2.0, 3.0)
                r["scene"] = f"layers:n={n}"
                rows.append(r)
        t = sorts.sort_table(Run(rows))
        self.assertEqual([r[0] for r in t.rows], ["layers:n=4", "layers:n=16"])

    def test_no_table_without_two_sorts(self):
        self.assertIsNone(sorts.sort_table(Run([row({}, 1.0, 2.0)])))


if __name__ == "__main__":
    unittest.main()
