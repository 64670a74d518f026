"""The `sipp-pomdp` command line.

Each command lives in its own module, which exposes ``add_arguments(parser)``
and ``run(args) -> int``. Modules are imported only when their command runs,
so `sipp-pomdp arena check` does not pay for importing torch.
"""

from __future__ import annotations

import argparse
import importlib
import os
import sys
from pathlib import Path

from sipp_pomdp.files import writable_folder_problem

# command name -> (module, one-line help)
COMMANDS = {
    "arena": ("sipp_pomdp.arena.cli", "check, show and smoke-run Animal-AI arena files"),
    "train": ("sipp_pomdp.run.train", "train an agent on a task, an arena file or an Atari game"),
    "evaluate": ("sipp_pomdp.run.evaluate", "success rate / score of a trained agent on fixed seeds"),
    "record": ("sipp_pomdp.run.record", "record MP4 videos of episodes, headless"),
    "report": ("sipp_pomdp.run.report", "plots and tables from run directories"),
    "sweep": ("sipp_pomdp.run.sweep", "train a grid of tasks x agents x seeds, locally or on a Ray cluster"),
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


class UsageError(Exception):
    """A bad command line (exit code 2, as argparse's own errors)."""


def check_output_path(path, option: str) -> Path:
    """Fail before any work if ``path`` cannot be written (its folder is made if missing)."""
    path = Path(path)
    if path.is_dir():
        raise UsageError(f"{option} {path}: is a folder; give a file name")
    try:
        path.parent.mkdir(parents=True, exist_ok=True)
    except OSError as exc:
        raise UsageError(f"{option} {path}: cannot make its folder: {exc.strerror or exc}") from None
    problem = writable_folder_problem(path.parent)
    if problem is None and path.exists() and not os.access(path, os.W_OK):
        problem = "the file is not writable"
    if problem:
        raise UsageError(f"{option} {path}: {problem}")
    return path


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
    module = importlib.import_module(args._module)
    prefix = f"sipp-pomdp {args.command}: error:"
    try:
        return int(module.run(args) or 0)
    except KeyboardInterrupt:
        print(f"sipp-pomdp {args.command}: interrupted", file=sys.stderr)
        return 130
    except UsageError as exc:
        print(f"{prefix} {one_line(exc)}", file=sys.stderr)
        return 2
    except Exception as exc:  # noqa: BLE001 - the last line of defence: one line, not a traceback
        if os.environ.get("SIPP_POMDP_TRACEBACK"):
            raise
        from sipp_pomdp.arena.config import ArenaFileError

        known = (ArenaFileError, FileNotFoundError, PermissionError, ValueError, OSError)
        name = "" if isinstance(exc, known) else f"{type(exc).__name__}: "
        print(f"{prefix} {name}{one_line(exc)}", file=sys.stderr)
        return 1


if __name__ == "__main__":
    sys.exit(main())
