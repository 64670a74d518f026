"""The `sipp-pomdp` command line.

Each command lives in its own module, which exposes ``add_arguments(parser)``
and ``run(args) -> int``. Modules are imported only when their command runs,
so `sipp-pomdp arena check` does not pay for importing torch.
"""

from __future__ import annotations

import argparse
import importlib
import sys

# command name -> (module, one-line help)
COMMANDS = {
    "arena": ("sipp_pomdp.arena.cli", "check, show and smoke-run Animal-AI arena files"),
    "train": ("sipp_pomdp.train", "train an agent on a task, an arena file or an Atari game"),
    "evaluate": ("sipp_pomdp.evaluate", "success rate / score of a trained agent on fixed seeds"),
    "record": ("sipp_pomdp.video", "record MP4 videos of episodes, headless"),
    "report": ("sipp_pomdp.report", "plots and tables from run directories"),
    "sweep": ("sipp_pomdp.sweep", "train a grid of tasks x agents x seeds, locally or on a Ray cluster"),
    "bench": ("sipp_pomdp.bench", "throughput benchmarks (env, train, atari, peers)"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sipp-pomdp",
        description="Self-imitating PPO on pixel POMDPs: Animal-AI arenas on MuJoCo and Atari.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, (module_name, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.set_defaults(_module=module_name)
        module = importlib.import_module(module_name)
        module.add_arguments(p)
    return parser


def main(argv: list[str] | None = None) -> int:
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    args = parser.parse_args(argv)
    module = importlib.import_module(args._module)
    return int(module.run(args) or 0)


if __name__ == "__main__":
    sys.exit(main())
