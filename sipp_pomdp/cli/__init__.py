"""The `sipp-pomdp` command line: all of its argparse, and the glue from parsed arguments to
library calls. The library modules take ordinary arguments and never see a Namespace.

One module per command (arena, train, evaluate, record, demos, report, sweep, bench), each with
``add_arguments(parser)`` and ``run(args) -> int``. Building the parser imports the library
modules the commands call, except those that import torch (run.train, bench.train,
bench.atari): those are imported inside their command's ``run``, so `sipp-pomdp --help` and
`sipp-pomdp arena check` do not wait seconds for torch.
"""

from __future__ import annotations

import argparse
import os
import sys

from sipp_pomdp.arena.config import ArenaFileError
from sipp_pomdp.cli import arena, bench, demos, evaluate, record, report, sweep, train
from sipp_pomdp.files import UsageError, check_output_path  # noqa: F401 - the CLI's error helpers, re-exported

# command name -> (module, one-line help)
COMMANDS = {
    "arena": (arena, "check, show and smoke-run Animal-AI arena files"),
    "train": (train, "train an agent on a task, an arena file or an Atari game"),
    "evaluate": (evaluate, "success rate / score of a trained agent on fixed seeds"),
    "record": (record, "record MP4 videos of episodes, headless"),
    "demos": (demos, "record a scripted controller's successes for REPLAY's buffer (replay.seed_episodes)"),
    "report": (report, "plots and tables from run directories"),
    "sweep": (sweep, "train a grid of tasks x agents x seeds, locally or on a Ray cluster"),
    "bench": (bench, "throughput benchmarks (env, train, atari, peers)"),
}


def build_parser() -> argparse.ArgumentParser:
    parser = argparse.ArgumentParser(
        prog="sipp-pomdp",
        description="Self-imitating PPO on pixel POMDPs: Animal-AI arenas on MuJoCo and Atari.",
    )
    sub = parser.add_subparsers(dest="command", metavar="COMMAND", required=True)
    for name, (module, help_text) in COMMANDS.items():
        p = sub.add_parser(name, help=help_text, description=help_text)
        p.set_defaults(_run=module.run)
        module.add_arguments(p)
    return parser


def one_line(exc: BaseException) -> str:
    """An exception as one line of at most 300 characters."""
    text = " ".join(str(exc).split()) or type(exc).__name__
    return text if len(text) <= 300 else text[:300] + "..."


def main(argv: list[str] | None = None) -> int:
    """Run a command; any error ends in one line on stderr and exit code 1 (2 for a bad
    command line), never a traceback. SIPP_POMDP_TRACEBACK=1 shows the traceback."""
    argv = sys.argv[1:] if argv is None else argv
    parser = build_parser()
    args = parser.parse_args(argv)
    prefix = f"sipp-pomdp {args.command}: error:"
    try:
        return int(args._run(args) or 0)
    except KeyboardInterrupt:
        print(f"sipp-pomdp {args.command}: interrupted", file=sys.stderr)
        return 130
    except UsageError as exc:
        print(f"{prefix} {one_line(exc)}", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, not a traceback
        if os.environ.get("SIPP_POMDP_TRACEBACK"):
            raise
        known = (ArenaFileError, FileNotFoundError, PermissionError, ValueError, OSError)
        name = "" if isinstance(exc, known) else f"{type(exc).__name__}: "
        print(f"{prefix} {name}{one_line(exc)}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
