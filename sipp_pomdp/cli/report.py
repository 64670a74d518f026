"""`sipp-pomdp report`: the arguments -> run.report's make_report or make_atari_report."""

from __future__ import annotations

import argparse
import functools
import sys
from pathlib import Path

from sipp_pomdp.run.report import ReportError, make_atari_report, make_report

METRICS = ("success_rate", "episode_return")


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("runs", nargs="+", metavar="RUN_DIR",
                        help="run directories, or folders holding run directories")
    parser.add_argument("--out", default="report", help="output directory (default: report/)")
    parser.add_argument("--atari", action="store_true",
                        help="RND vs RND+SIPP table per game beside the paper's quoted scores")
    parser.add_argument("--smooth", type=int, default=1, metavar="N",
                        help="trailing moving average over N logged points, curves only (default 1: none)")
    parser.add_argument("--grid-points", type=int, default=200,
                        help="points of the common live-step grid per task (default 200)")
    parser.add_argument("--final-fraction", type=float, default=0.1,
                        help="final performance = mean over each run's last fraction of live steps (default 0.1)")
    parser.add_argument("--zoom", type=float, default=None, metavar="STEPS",
                        help="also plot the curves up to STEPS live steps only (curves_to_<STEPS>.png/.svg), "
                             "for agents that end alike and part on the way; the tables are unchanged")
    parser.add_argument("--random", nargs="+", metavar="FILE.json",
                        help="`evaluate random --output` files (or folders of them), one per task: adds "
                             "aggregate.md/.csv, across tasks the IQM of normalised scores (random = 0, the "
                             "best run = 1) and P(agent > baseline) over all tasks, with rliable")
    parser.add_argument("--by", action="append", default=[], metavar="KEY",
                        help="split each agent's runs by the value of this config key as trained, e.g. "
                             "replay.prob: the rows of an ablation's table (repeatable)")
    parser.add_argument("--metric", choices=METRICS, default=None,
                        help="the metrics.csv column to report (default: success_rate on arenas, episode_return "
                             "elsewhere); e.g. success_rate for PointMaze's success curves and tables")


def run(args: argparse.Namespace) -> int:
    if args.smooth < 1:
        print("report: --smooth must be >= 1", file=sys.stderr)
        return 2
    if args.grid_points < 2:
        print("report: --grid-points must be >= 2", file=sys.stderr)
        return 2
    if not 0 < args.final_fraction <= 1:
        print("report: --final-fraction must be in (0, 1]", file=sys.stderr)
        return 2
    if args.zoom is not None and (args.atari or not args.zoom > 0):
        print("report: --zoom takes a positive number of live steps, and arena runs only", file=sys.stderr)
        return 2
    if args.random and args.atari:
        print("report: --random takes arena and state-based runs; --atari compares with the paper's table",
              file=sys.stderr)
        return 2
    if (args.by or args.metric) and args.atari:
        print("report: --by and --metric take arena and state-based runs; --atari compares RND with RND+SIPP "
              "per game on its score",
              file=sys.stderr)
        return 2
    make = make_atari_report if args.atari else functools.partial(make_report, zoom=args.zoom, random=args.random,
                                                                    by=tuple(args.by), metric=args.metric)
    try:
        written = make(args.runs, args.out, args.smooth, args.grid_points, args.final_fraction)
    except ReportError as exc:
        print(f"report: {exc}", file=sys.stderr)
        return 2
    table = Path(args.out) / ("atari.md" if args.atari else "final.md")
    print(table.read_text(), end="")
    if args.random:
        print((Path(args.out) / "aggregate.md").read_text(), end="")
    for path in written:
        print(f"wrote {path}")
    return 0
