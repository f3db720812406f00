"""The Indirect shadowing section (tests/fixtures/shadowing_a.json, hand-written): the talk's
figures beside ours, the table with its failed entry and its dropped nodes, the list lengths, the
charts and the images; and the OIT sections unchanged when the shadowing run is given with
others."""
import json
import os
import re
import shutil
import sys
import tempfile
import unittest

import numpy as np
from PIL import Image

HERE = os.path.dirname(os.path.abspath(__file__))
sys.path.insert(0, os.path.dirname(HERE))
sys.path.insert(0, HERE)

from oitreport import data, provenance, shadowing, shadowing_charts, tables  # noqa: E402
from oitreport.report import write_report  # noqa: E402
from test_report import fixture, read, write_artifacts  # noqa: E402

FAILED = "dragon/shadow/grid:128/1024x768"
DROPPED = "mecha:units=8/shadow/animate:2/512x384"
VIEWED = "dragon/shadow/1024x768"


def load():
    return provenance.label_runs([data.load(fixture("shadowing_a.json"))])[0]


def by_knobs(table):
    """{(scene, knobs): {column: cell}} of the section's table."""
    return {(r[0], r[2]): dict(zip(table.header, r)) for r in table.rows}


def copy_fixture(d, name):
    path = os.path.join(d, name)
    shutil.copyfile(fixture(name), path)
    return path


def write_views(results_path):
    """Artifacts beside a shadowing results file: the four views of one entry (no scenes: the
    OIT layers and gallery have nothing to read there)."""
    d = os.path.splitext(results_path)[0] + ".artifacts"
    os.makedirs(d)
    views = {}
    for i, key in enumerate(("direct", "indirect", "blocked", "difference")):
        img = np.zeros((12, 16, 4), np.uint8)
        img[..., 3], img[2:10, 3:13, i % 3] = 255, 60 * (i + 1)
        views[key] = f"dragon-shadow-{key}.png"
        Image.fromarray(img).save(os.path.join(d, views[key]))
    entry = {"image": views["blocked"], "scene": "dragon/1024x768", "views": views}
    with open(os.path.join(d, "manifest.json"), "w") as f:
        json.dump({"entries": {VIEWED: entry}}, f)


class TableTest(unittest.TestCase):
    def setUp(self):
        self.run = load()
        self.t = by_knobs(shadowing.device_table(self.run))

    def test_unfinished_rays_are_flagged(self):
        (r,) = [r for r in shadowing.shadow_rows(self.run) if r["name"] == VIEWED]
        self.assertEqual(len(shadowing.warnings(self.run)), 1)  # nodes dropped only
        r["pixels_unfinished"] = 50
        (w,) = [w for w in shadowing.warnings(self.run) if w.startswith("Rays cut short")]
        self.assertIn(f"`{VIEWED}`", w)
        self.assertIn("50 pixels", w)

    def test_failed_entry_is_failed_never_zeros(self):
        row = self.t[("dragon", "grid=128")]
        self.assertEqual(row["fps"], "FAILED: grid node pool of 2048 MiB is past "
                                     "maxStorageBufferRange")
        others = [c for h, c in row.items() if h not in ("scene", "extent", "knobs", "fps")]
        self.assertEqual(set(others), {"---"})  # its gpu_ms 0 and nodes_dropped 0 not shown

    def test_row_of_a_measured_entry(self):
        row = self.t[("dragon", "defaults")]
        self.assertEqual([row[k] for k in ("fps", "G-buffer ms", "grid build ms", "rays ms",
                                           "rays/s", "triangles/s", "list mean / max",
                                           "nodes dropped", "MiB")],
                         ["125", "0.80", "1.20", "3.70", "900M", "80M", "7.52 / 40", "0", "6.12"])

    def test_dropped_nodes_are_flagged(self):
        self.assertEqual(self.t[("mecha:units=8", "animate=2")]["nodes dropped"],
                         "DROPPED 1500 of 49800")
        (w,) = shadowing.warnings(self.run)
        self.assertIn(f"`{DROPPED}`", w)
        self.assertIn("1500 dropped", w)

    def test_figures_beside_the_talk(self):
        t = shadowing.figures_table(shadowing.chosen_runs([self.run]))
        self.assertEqual(t.header, ["figure", "talk: Radeon HD 5870, 1024x768", "Device A"])
        fps, rays, tris = t.rows
        self.assertEqual(fps[1:], ["60-200 fps", "80.0-200 fps (slowest dragon 1024x768 grid=64; "
                                   "fastest mecha:units=8 512x384 grid=32; 6 entries, 1 failed)"])
        # Six measured: the lower middle one is the median.
        self.assertEqual(rays[1:], ["300M/s", "best 1.1G/s (x3.67; dragon 1024x768 grid=64), "
                                    "median 650M/s (x2.17; mecha:units=8 512x384 grid=64) of 6"])
        self.assertEqual(tris[1], "300K/s")
        self.assertTrue(tris[2].startswith("best 150M/s (x500; mecha:units=8 512x384 grid=32)"))

    def test_list_lengths_of_one_entry_a_scene(self):
        t = shadowing.histogram_table(self.run)
        self.assertEqual([r[:2] for r in t.rows], [["dragon", "1024x768 defaults"],
                                                   ["mecha:units=8", "512x384 grid=32"]])
        self.assertEqual(t.header[5:], ["length 0", "length 1", "length 2-3", "length 4-7",
                                        "length 8-15", "length 16-31", "length 32-63"])
        self.assertEqual(t.rows[0][5:], ["26768", "1000", "1500", "1800", "1200", "400", "100"])
        self.assertEqual(t.rows[1][-1], "0")  # past its longest list (30): empty, not unknown

    def test_a_bucket_not_written_below_the_longest_list_is_missing(self):
        r = data.Row({"list_max": 40.0, "list_hist_1": 5.0})
        self.assertEqual(shadowing.bucket_cell(r, 1), "5")
        self.assertEqual(shadowing.bucket_cell(r, 32), "---")
        self.assertEqual(shadowing.bucket_cell(r, 64), "0")

    def test_lines_of_entries_that_differ_only_in_grid(self):
        lines, left_out = shadowing_charts.grid_lines(self.run)
        self.assertEqual(lines, {"dragon 1024x768": [(16, 160), (32, 125), (64, 80)],
                                 "mecha:units=8 512x384": [(32, 200), (64, 160)]})
        self.assertEqual(left_out, [FAILED])

    def test_si(self):
        self.assertEqual([shadowing.si(v) for v in (300e6, 300e3, 1.234e9, 12.0, None)],
                         ["300M", "300K", "1.23G", "12", "---"])


class OitSectionsTest(unittest.TestCase):
    def test_oit_view_leaves_out_the_workload(self):
        run = load()
        self.assertIsNone(data.oit_view(run))
        talk = data.load(fixture("talk_a.json"))
        self.assertIs(data.oit_view(talk), talk)
        talk.rows.append(run.rows[0])  # a shadow entry inside another suite's file
        view = data.oit_view(talk)
        self.assertEqual(len(view.rows), len(talk.rows) - 1)
        self.assertNotIn("shadow", {r["technique"] for r in view.rows})
        self.assertNotIn("shadow", data.extra_rows([talk, run]))

    def test_shadow_passes_in_frame_order(self):
        run = load()
        row = next(r for r in run.rows if r["name"] == VIEWED)
        order = ["gbuffer", "rsm", "grid build", "indirect", "rays", "composite"]
        self.assertEqual(set(row.passes_ms()), set(order + ["untimed"]))  # no context: by name
        run.context["oitbench_workloads"] = {"shadow": {"passes": order}}  # as bench writes it
        self.assertEqual(list(row.passes_ms()), order + ["untimed"])

    def test_tables_called_with_the_workload_do_not_list_it(self):
        runs = [load(), data.load(fixture("talk_a.json"))]
        extra = tables.talk_table(runs, extra=True)
        self.assertNotIn("shadow", [r[0] for r in extra.rows])

    def test_mixed_with_other_suites_the_oit_sections_are_unchanged(self):
        with tempfile.TemporaryDirectory() as d:
            def report(names, out):
                paths = [copy_fixture(d, n) if n in ("talk_a.json", "shadowing_a.json")
                         else fixture(n) for n in names]
                s = write_report([data.load(p) for p in paths], os.path.join(d, out))
                return s, read(os.path.join(d, out, "report.md"))
            write_artifacts(os.path.join(d, "talk_a.json"))
            write_views(os.path.join(d, "shadowing_a.json"))
            others = ["talk_a.json", "talk_b.json", "knobs_a.json", "stability_a.json"]
            alone, md_alone = report(others, "alone")
            # The shadowing file first: it must not be the one per_pass or the gallery take.
            mixed, md_mixed = report(["shadowing_a.json"] + others, "mixed")

            def oit(md):
                return md[md.index("## Scenes"):md.index("## Indirect shadowing")]
            self.assertEqual(oit(md_alone), oit(md_mixed))
            self.assertNotIn("shadow", oit(md_mixed))
            for key in ("pareto", "layers", "passes", "stability_charts"):
                self.assertEqual([c.key for c in alone[key]], [c.key for c in mixed[key]], key)
            self.assertEqual(len(mixed["gallery"]), 1)
            self.assertIn("No `shadowing` suite results given.", md_alone)
            # The file is in the provenance and in Every entry, with its own table.
            self.assertIn("| shadowing_a.json | Device A (driver 1) |", md_mixed)
            self.assertIn("### Device A, shadowing suite, `shadowing_a.json`, indirect "
                          "shadowing", md_mixed)
            self.assertIn(f"| {FAILED} | FAILED: grid node pool", md_mixed)


class WholeSectionTest(unittest.TestCase):
    def test_markdown_html_charts_and_images(self):
        with tempfile.TemporaryDirectory() as d:
            path = copy_fixture(d, "shadowing_a.json")
            write_views(path)
            out = os.path.join(d, "report")
            s = write_report([data.load(path), data.load(fixture("talk_a.json"))], out)
            md, page = read(os.path.join(out, "report.md")), read(os.path.join(out, "report.html"))
            section = md[md.index("## Indirect shadowing"):md.index("## Every entry")]
            html = page[page.index('id="shadowing"'):page.index('id="entries"')]
            for text in ("60-200 fps", "300M/s", "300K/s", "Radeon HD 5870", "best 1.1G/s",
                         "median 650M/s", "FAILED: grid node pool", "DROPPED 1500 of 49800",
                         "length 32-63", f"Nodes dropped: `{DROPPED}`"):
                self.assertIn(text, section)
                self.assertIn(text.replace("`", "<code>", 1).replace("`", "</code>", 1), html)
            self.assertRegex(html, r'<td class="right fails">FAILED: grid node pool')
            self.assertRegex(html, r'<td class="right fails">DROPPED 1500')
            self.assertIn('<p class="warn">', html)
            (dev,) = s["shadowing"]["devices"]
            self.assertEqual([c.key for c in dev.charts],
                             ["shadow-grid-device-a", "shadow-rays-device-a"])
            for c in dev.charts:
                for f in (c.png, c.svg):
                    self.assertGreater(os.path.getsize(os.path.join(out, f)), 1000, f)
                    self.assertIn(f, section)
                self.assertIn(c.svg, html)
            self.assertIn("grid: cells per side (log2)", read(os.path.join(out, dev.charts[0].svg)))
            # The four views side by side, copied beside the report.
            ((name, shown),) = dev.views
            self.assertEqual(name, VIEWED)
            self.assertEqual([label for label, _ in shown], [v for _, v in shadowing.VIEWS])
            for _, f in shown:
                self.assertTrue(os.path.isfile(os.path.join(out, f)), f)
                self.assertIn(f"]({f})", section)
            self.assertEqual(len(re.findall(r"<img src=\"shadowing/", html)), 4)
            for r in re.findall(r'(?:src|href)="([^"]+)"', page):
                self.assertTrue(r.startswith("#") or os.path.isfile(os.path.join(out, r)), r)


if __name__ == "__main__":
    unittest.main()
