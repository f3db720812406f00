"""Builds the report: tables and charts from the runs, then report.md and report.html."""
import html
import os

import jinja2

from . import charts, tables
from .data import devices

TALK_NOTE = ("fps from GPU timestamps (our frame: the opaque pass plus the technique's passes, "
             "1024x768), the talk's fps (Radeon HD 5870 era), and in parentheses each one's ratio "
             "to Linked List on the same device. `---`: not measured (the talk's table has no "
             "teapot entry for bucket and dual depth peeling).")


def build(runs, out_dir):
    gallery_device, gallery = charts.gallery(runs, out_dir)
    sections = {
        "talk": tables.talk_table(runs),
        "extra": tables.talk_table(runs, extra=True),
        "memory": tables.memory_table(runs),
        "aa": tables.aa_table(runs),
        "aa_charts": charts.aa_edges(runs, out_dir),
        "pareto": charts.speed_accuracy(runs, out_dir),
        "layers": charts.layers(runs, out_dir),
        "scaling": charts.scaling(runs, out_dir),
        "stability": [(r.device, tables.stability_table(r)) for r in runs if r.suite == "stability"],
        "stability_charts": charts.stability(runs, out_dir),
        "passes": charts.per_pass(runs, out_dir),
        "gallery": gallery,
        "gallery_device": gallery_device,
        "entries": [(f"{r.device}, {r.suite} suite", tables.entries_table(r)) for r in runs],
        "inputs": [(os.path.basename(r.path), r.device, r.suite, len(r.rows)) for r in runs],
        "devices": devices(runs),
    }
    return sections


def markdown(s):
    out = ["# oitbench report\n",
           "Results: " + "; ".join(f"`{f}` ({d}, {suite} suite, {n} entries)"
                                   for f, d, suite, n in s["inputs"]) + "\n",
           "## The talk's table\n", TALK_NOTE + "\n", s["talk"].markdown(),
           "## Our extra rows\n", "Techniques the talk's table does not have, same frame.\n",
           s["extra"].markdown(),
           "## Memory per technique\n", "The technique's own buffers and images (not the scene "
           "or the opaque targets), and per fragment it stored.\n", s["memory"].markdown(),
           "## The cost of anti-aliasing\n", s["aa"].note + "\n", s["aa"].markdown()]
    for c in s["aa_charts"]:
        out.append(f"![{c.title}]({c.png})\n\n{c.caption} ([SVG]({c.svg}))\n")

    def chart_section(title, items, empty):
        out.append(f"## {title}\n")
        if not items:
            out.append(empty + "\n")
        for c in items:
            out.append(f"![{c.title}]({c.png})\n\n{c.caption} ([SVG]({c.svg}))\n")

    chart_section("Speed against accuracy", s["pareto"], "No `knobs` suite results given.")
    chart_section("Layers", s["layers"], "No results with `--artifacts` images given.")
    chart_section("Scaling", s["scaling"], "No `scaling` suite results given.")
    out.append("## Stability\n")
    if not s["stability"]:
        out.append("No `stability` suite results given.\n")
    for device, t in s["stability"]:
        out += [f"### {device}\n", t.note + "\n", t.markdown()]
    for c in s["stability_charts"]:
        out.append(f"![{c.title}]({c.png})\n")
    chart_section("GPU time per pass", s["passes"], "No talk scenes in the results.")
    out.append("## Gallery\n")
    if not s["gallery"]:
        out.append("No results with `--artifacts` images given.\n")
    else:
        out.append(f"Images from {s['gallery_device']}; beside each, its difference from the "
                   "reference (heat map, 16/255 or more at full scale).\n")
    for scene, ref, items in s["gallery"]:
        out += [f"### {scene}\n", f"reference (linked list, exact): ![reference]({ref})\n"]
        out += [f"- `{name}` (max difference {255 * mx:.0f}/255): ![{name}]({img}) ![difference]({diff})"
                for name, img, diff, mx in items]
        out.append("")
    out.append("## Every entry\n")
    for title, t in s["entries"]:
        out += [f"### {title}\n", t.markdown()]
    return "\n".join(out)


def render_html(s):
    env = jinja2.Environment(
        loader=jinja2.FileSystemLoader(os.path.join(os.path.dirname(__file__), "templates")),
        autoescape=jinja2.select_autoescape(["html", "j2"]), undefined=jinja2.StrictUndefined)
    return env.get_template("report.html.j2").render(s=s, talk_note=TALK_NOTE)


def write(path, text):
    with open(path + ".tmp", "w") as f:
        f.write(text)
    os.replace(path + ".tmp", path)


def write_report(runs, out_dir):
    os.makedirs(out_dir, exist_ok=True)
    s = build(runs, out_dir)
    write(os.path.join(out_dir, "report.md"), markdown(s))
    write(os.path.join(out_dir, "report.html"), render_html(s))
    return s
