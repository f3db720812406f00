#!/usr/bin/env python3
"""Turns `oitbench render --json` lines into a Markdown table: GPU ms per pass, memory, and
error against the linked-list reference, one row per (scene, technique, knobs, extent)."""
import argparse
import json
import os
import sys


def mib(n):
    return f"{n / 2**20:.2f} MiB"


def knobs(k):
    return ", ".join(f"{name}={value}" for name, value in sorted(k.items())) or "-"


def table(rows):
    out = []
    devices = sorted({r["device"]["name"] for r in rows})
    out.append(f"Device: {', '.join(devices)}\n")
    out.append("| scene | technique | knobs | extent | GPU ms per pass | frame ms | memory | "
               "dropped | RMSE | max error | pixels > 2/255 |")
    out.append("|---|---|---|---|---|---:|---:|---:|---:|---:|---:|")
    for r in sorted(rows, key=lambda r: (r["scene"], r["technique"], knobs(r["knobs"]))):
        passes = ", ".join(f"{p['name']} {p['ms']:.3f}" for p in r["passes"])
        e = r.get("error")
        err = (f"{e['rmse']:.5f} | {e['max'] * 255:.0f}/255 | {100 * e['fraction_over']:.3f}%"
               if e else "- | - | -")
        ext = f"{r['extent']['width']}x{r['extent']['height']}"
        out.append(f"| {r['scene']} | {r['technique']} | {knobs(r['knobs'])} | {ext} | {passes} | "
                   f"{r['gpu_ms']:.3f} | {mib(r['memory']['total'])} | "
                   f"{r['fragments']['dropped']} | {err} |")
    return "\n".join(out) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("results", help="file of JSON lines from `oitbench render --json`")
    ap.add_argument("--out", required=True, help="Markdown file to write")
    args = ap.parse_args()
    try:
        with open(args.results) as f:
            rows = [json.loads(line) for line in f if line.strip()]
    except (OSError, json.JSONDecodeError) as e:
        sys.exit(f"table.py: cannot read {args.results}: {e}")
    text = "# oitbench results\n\n" + table(rows)
    tmp = args.out + ".tmp"
    with open(tmp, "w") as f:
        f.write(text)
    os.replace(tmp, args.out)


if __name__ == "__main__":
    main()
