"""`sipp-pomdp demos`: a scripted controller's successful episodes -> a file for ``replay.seed_episodes``."""

from __future__ import annotations

import argparse
import sys

from sipp_pomdp.envs import TASKS
from sipp_pomdp.files import check_output_path
from sipp_pomdp.run.rundir import DEFAULT_AGENT


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("--task", required=True, help="one of the five tasks (goal, goal_behind_wall, ...)")
    parser.add_argument("--episodes", type=int, default=10, help="successful episodes to record (default 10, "
                        "REPLAY's buffer size)")
    parser.add_argument("--agent", default=DEFAULT_AGENT,
                        help=f"the preset whose env settings the episodes are recorded in (default {DEFAULT_AGENT}); "
                             "a run loads them only if its env is the same")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override an env field as train does, e.g. --set env.frame_skip=4 (repeatable)")
    parser.add_argument("--out", required=True, metavar="FILE.pt", help="where the episodes go")
    parser.add_argument("--no-progress", action="store_true", help="no line per episode")


def run(args: argparse.Namespace) -> int:
    from sipp_pomdp.run.config import apply_set, resolve_config, validate
    from sipp_pomdp.run.demos import describe, record_scripted, save_episodes

    if args.task not in TASKS:
        print(f"sipp-pomdp demos: error: unknown task {args.task!r}; tasks: {', '.join(TASKS)}", file=sys.stderr)
        return 2
    if args.episodes < 1:
        print("sipp-pomdp demos: error: --episodes must be >= 1", file=sys.stderr)
        return 2
    check_output_path(args.out, "--out")
    config = resolve_config(args.agent, "arena", args.task, 0)
    for item in args.set:
        apply_set(config, item)
    validate(config)
    episodes, seeds = record_scripted(config["env"], args.episodes, progress=not args.no_progress)
    save_episodes(args.out, episodes, config["env"], seeds, source=f"scripted route controller, task {args.task}")
    print(f"sipp-pomdp demos: {args.out}: {describe(episodes)}; train with "
          f"--set replay.seed_episodes={args.out}")
    return 0
