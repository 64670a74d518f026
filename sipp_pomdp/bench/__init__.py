"""`sipp-pomdp bench KIND`: throughput benchmarks.

Each benchmark is a module of this package with ``add_arguments(parser)`` and
``run(args)``; figures are ratios against a baseline measured in the same run,
because the machines are shared and noisy.
"""

from __future__ import annotations

import argparse
import importlib

BENCHMARKS = {
    "env": ("sipp_pomdp.bench.env", "arena env steps/s beside the raw MuJoCo limit; vector envs"),
    "train": ("sipp_pomdp.bench.train", "PPO training steps/s beside Stable-Baselines3; REPLAY overhead"),
    "atari": ("sipp_pomdp.bench.atari", "RND training steps/s on Gravitar beside the raw vector env"),
    "peers": ("sipp_pomdp.bench.peers", "steps/s beside Memory Maze and Miniworld"),
}


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="bench", metavar="KIND", required=True)
    for name, (module_name, help_text) in BENCHMARKS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.set_defaults(_bench_module=module_name)
        importlib.import_module(module_name).add_arguments(p)


def run(args: argparse.Namespace) -> int:
    module = importlib.import_module(args._bench_module)
    return int(module.run(args) or 0)
