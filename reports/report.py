#!/usr/bin/python3
"""oitbench report: Google Benchmark JSON from `oitbench bench` -> DIR/report.md, DIR/report.html
and DIR/charts/*.png|svg. Several results files (say lavapipe and an H100, or the talk, knobs,
scaling and stability suites) go side by side, labelled by device. Images for the layers charts
and the gallery come from `oitbench bench --artifacts`, found beside each results file."""
import argparse
import os
import sys
import tempfile

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from oithistory.shards import ShardError, join  # noqa: E402
from oitreport.data import ResultsError, load  # noqa: E402
from oitreport.report import write_report  # noqa: E402


def main(argv=None):
    ap = argparse.ArgumentParser(prog="oitbench report", description=__doc__)
    ap.add_argument("results", nargs="+", help="results JSON from `oitbench bench --benchmark_out`")
    ap.add_argument("--out", required=True, help="folder to write the report into")
    ap.add_argument("--history", help="a history report's folder (oitbench history report "
                    "--out DIR), linked from the report's top")
    args = ap.parse_args(argv)
    with tempfile.TemporaryDirectory() as tmp:
        try:  # the shards of one run (bench --shard K/N) are read as that one run
            runs = [load(p) for p in join(args.results, tmp)]
        except (ResultsError, ShardError) as e:
            print(f"oitbench report: error: {e}", file=sys.stderr)
            return 1
    history = None
    if args.history:
        page = os.path.join(args.history, "history.html")
        if not os.path.isfile(page):
            print(f"oitbench report: error: {page} does not exist (oitbench history report "
                  f"--out {args.history} writes it)", file=sys.stderr)
            return 1
        history = os.path.relpath(page, args.out)
    write_report(runs, args.out, history=history)
    print(f"report: {os.path.join(args.out, 'report.html')} and report.md", file=sys.stderr)
    return 0


if __name__ == "__main__":
    sys.exit(main())
