"""`sipp-pomdp train`: the arguments of a training run -> run.train."""

from __future__ import annotations

import argparse
import signal
import sys
from pathlib import Path

import yaml

from sipp_pomdp.agent.config import ConfigError
from sipp_pomdp.run import rundir
from sipp_pomdp.run.rundir import DEFAULT_AGENT, RunDirError
from sipp_pomdp.vector.slots import default_env_workers


def add_arguments(parser: argparse.ArgumentParser) -> None:
    env = parser.add_mutually_exclusive_group()
    env.add_argument("--task", help="one of the five SIPP tasks, e.g. goal, goal_tunnel")
    env.add_argument("--arena", metavar="FILE", help="an Animal-AI arena YAML file")
    env.add_argument("--atari", metavar="GAME", help="an Atari game, e.g. Gravitar")
    env.add_argument("--gym", metavar="ID", help="a Gymnasium env: a uint8 image observation (resized to 84x84, "
                     "stacked 4; e.g. MiniWorld-Maze-v0) with Discrete actions, or a vector or Dict one with Discrete "
                     "or Box actions for the MLP presets (e.g. Hopper-v4 --agent ppo_mlp, "
                     "PointMaze_Medium_Diverse_GR-v3); module:Id imports module first")
    parser.add_argument("--gym-kwargs", metavar="MAPPING", help="keyword arguments of gymnasium.make for --gym, "
                        "as YAML or JSON, e.g. '{max_episode_steps: 500}'")
    parser.add_argument("--agent", help=f"preset name in agents/ or a preset file (default {DEFAULT_AGENT})")
    parser.add_argument("--seed", type=int, help="run seed (default 0)")
    parser.add_argument("--steps", type=int, help="live env steps to train for (default: the preset's total_steps); "
                             "with --resume, a new budget for the run")
    parser.add_argument("--num-envs", type=int, help="env slots (default: the preset's num_envs)")
    parser.add_argument("--device", default="cpu", help="torch device, e.g. cpu or cuda (default cpu)")
    parser.add_argument("--run-dir", help="where to write the run (default runs/TASK-AGENT-seedN)")
    parser.add_argument("--resume", metavar="RUN_DIR", help="continue the run in RUN_DIR from its last checkpoint")
    parser.add_argument("--set", action="append", default=[], metavar="KEY=VALUE",
                        help="override any config field, e.g. --set ppo.lr=3e-4 (repeatable)")
    parser.add_argument("--env-workers", type=int, metavar="N",
                        help="env worker processes besides the training process, which steps a share "
                             "of the envs too; 0 = all in the training process (default: one per CPU "
                             "core besides its own, at most --num-envs minus one)")
    parser.add_argument("--video-every", type=int, default=0, metavar="N",
                        help="record an episode video into RUN/videos every N live steps (0 = never)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    # here, not at the top: run.train imports torch, which `sipp-pomdp --help` should not wait for
    from sipp_pomdp.run.stop import Stopped
    from sipp_pomdp.run.train import check_device, resolve_run, train

    # SIGTERM (a scheduler's stop) before the training loop unwinds like Ctrl-C: env workers and
    # logs are closed; the loop itself stops at its iteration's end with a checkpoint (run/stop.py)
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(128 + signal.SIGTERM))

    try:
        check_device(args.device)
        if args.env_workers is not None and args.env_workers < 0:
            raise RunDirError(f"--env-workers {args.env_workers}: expected 0 (step the envs in this process) or more")
        if args.video_every < 0:
            raise RunDirError(f"--video-every {args.video_every}: expected 0 (never) or more live steps")
        config, run_dir, resume = resolve_run(_env(args), args.agent, args.seed, args.steps, args.num_envs, args.set,
                                              args.device, args.run_dir, args.resume, _gym_kwargs(args))
        rundir.check_writable(run_dir)
        workers = default_env_workers(config["num_envs"]) if args.env_workers is None else args.env_workers
        train(config, run_dir, device=args.device, resume=resume, progress=not args.no_progress,
              video_every=args.video_every, env_workers=workers)
    except Stopped as exc:  # asked to stop, and it did, with its checkpoint: not an error
        print(f"sipp-pomdp train: {exc}", file=sys.stderr)
        return exc.returncode
    except rundir.RunLocked as exc:  # nothing wrong with the command: the run is busy
        print(f"sipp-pomdp train: error: {exc}", file=sys.stderr)
        return 1
    except (ConfigError, RunDirError) as exc:
        print(f"sipp-pomdp train: error: {exc}", file=sys.stderr)
        return 2
    return 0


def _env(args: argparse.Namespace) -> tuple[str, str] | None:
    """(kind, name) of --task, --arena or --atari; None if none was given."""
    if args.task:
        return "arena", args.task
    if args.arena:
        path = Path(args.arena)
        if not path.is_file():
            raise RunDirError(f"arena file {args.arena} does not exist")
        return "arena", str(path.resolve())
    if args.atari:
        return "atari", args.atari
    if args.gym:
        return "gym", args.gym
    return None


def _gym_kwargs(args: argparse.Namespace) -> dict | None:
    """--gym-kwargs read as a YAML (or JSON) mapping; None when not given."""
    if args.gym_kwargs is None:
        return None
    if not args.gym:
        raise RunDirError("--gym-kwargs is for --gym envs only")
    try:
        kwargs = yaml.safe_load(args.gym_kwargs)
    except yaml.YAMLError as exc:
        raise RunDirError(f"--gym-kwargs: not YAML or JSON: {str(exc).splitlines()[0]}") from None
    if not isinstance(kwargs, dict):
        raise RunDirError(f"--gym-kwargs: expected a mapping such as '{{max_episode_steps: 500}}', got {kwargs!r}")
    return kwargs
