"""`sipp-pomdp record`: the arguments -> an env spec, a policy and run.record."""

from __future__ import annotations

import argparse
import sys
from pathlib import Path

from sipp_pomdp.envs import TASKS
from sipp_pomdp.files import check_output_path
from sipp_pomdp.run.record import (DEFAULT_ARENA_FPS, DEFAULT_ARENA_SCALE, DEFAULT_ATARI_FPS, DEFAULT_ATARI_SCALE,
                                   EnvSpec, load_recording_policy, make_recording_env, record)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.add_argument("policy", metavar="POLICY",
                        help="a run directory, a checkpoint (.pt), or 'random'")
    env = parser.add_mutually_exclusive_group()
    env.add_argument("--task", help="one of the five tasks (goal, goal_behind_wall, ...)")
    env.add_argument("--arena", metavar="FILE", help="an Animal-AI arena file")
    env.add_argument("--atari", metavar="GAME", help="an Atari game, e.g. Gravitar")
    parser.add_argument("--episodes", type=int, default=1, help="episodes to record (default 1)")
    parser.add_argument("--seeds", type=int, nargs="+", metavar="SEED",
                        help="one reset seed per episode (default: 0, 1, ..., episodes-1)")
    parser.add_argument("--out", metavar="FILE.mp4", help="where the video goes (default: under videos/)")
    parser.add_argument("--fps", type=float, help=f"frames per second (default {DEFAULT_ARENA_FPS} arenas, "
                                                   f"{DEFAULT_ATARI_FPS} Atari)")
    parser.add_argument("--scale", type=int, help="nearest-neighbour upscaling of the frame "
                        f"(default {DEFAULT_ARENA_SCALE} arenas, {DEFAULT_ATARI_SCALE} Atari)")
    parser.add_argument("--overhead-size", type=int, help="overhead view in pixels (default 84 x scale)")
    parser.add_argument("--max-steps", type=int, help="cut episodes at this many agent steps")
    parser.add_argument("--quality", choices=["fast", "high"], help="arena render quality")
    parser.add_argument("--deterministic", action="store_true", help="take the most probable action")
    parser.add_argument("--hold", type=float, default=0.5, metavar="SECONDS",
                        help="repeat each episode's last frame this long (default 0.5)")
    parser.add_argument("--device", default="cpu", help="torch device for the policy (default cpu)")


def _env_spec(args: argparse.Namespace, config: dict | None) -> EnvSpec:
    if args.task:
        if args.task not in TASKS:
            raise ValueError(f"unknown task {args.task!r}; tasks: {', '.join(TASKS)}")
        spec = EnvSpec("arena", args.task)
    elif args.arena:
        if not Path(args.arena).is_file():
            raise FileNotFoundError(f"{args.arena}: no such arena file")
        spec = EnvSpec("arena", args.arena)
    elif args.atari:
        spec = EnvSpec("atari", args.atari)
    elif config is not None:
        spec = EnvSpec.from_config(config)  # the env the policy was trained on
    else:
        raise ValueError("say what to record on: --task, --arena or --atari")
    if config is not None and config["env"]["kind"] != spec.kind:
        raise ValueError(f"the policy was trained on {config['env']['kind']} {config['env']['name']!r}; "
                         f"it cannot play {'an' if spec.kind == 'arena' else 'an Atari game'} {spec.name!r}")
    kwargs = dict(spec.kwargs)
    if spec.kind == "arena" and config is not None and config["env"]["kind"] == "arena":
        # Frames as the policy saw them in training (frame-skip, size, reward), on whichever arena.
        trained = EnvSpec.from_config(config)
        kwargs = {**dict(trained.kwargs), **kwargs}
        spec = EnvSpec(spec.kind, spec.name, spec.kwargs, trained.frame_stack)
    if args.max_steps is not None:
        kwargs["max_steps"] = args.max_steps
    if args.quality is not None:
        if spec.kind != "arena":
            raise ValueError("--quality is for arenas")
        kwargs["quality"] = args.quality
    return EnvSpec(spec.kind, spec.name, tuple(sorted(kwargs.items())), spec.frame_stack)


def _default_out(args: argparse.Namespace, spec: EnvSpec, seeds: list[int]) -> Path:
    seed_part = f"seed{seeds[0]}" if len(seeds) == 1 else f"seeds{seeds[0]}-{seeds[-1]}"
    source = Path(args.policy)
    if args.policy != "random" and source.is_dir():
        return source / "videos" / f"{spec.label}_{seed_part}.mp4"
    policy = "random" if args.policy == "random" else source.stem
    return Path("videos") / f"{spec.label}_{policy}_{seed_part}.mp4"


def run(args: argparse.Namespace) -> int:
    if args.seeds is not None:
        seeds = list(args.seeds)
    elif args.episodes >= 1:
        seeds = list(range(args.episodes))
    else:
        print("record: --episodes must be >= 1", file=sys.stderr)
        return 2
    if args.seeds is not None and args.episodes not in (1, len(seeds)):
        print(f"record: --episodes {args.episodes} but {len(seeds)} seeds given", file=sys.stderr)
        return 2
    if args.fps is not None and not args.fps > 0:
        print(f"record: --fps {args.fps:g}: expected a positive number of frames per second", file=sys.stderr)
        return 2
    for option in ("scale", "overhead_size", "max_steps"):
        value = getattr(args, option)
        if value is not None and value < 1:
            print(f"record: --{option.replace('_', '-')} {value}: expected 1 or more", file=sys.stderr)
            return 2
    if args.out:
        check_output_path(args.out, "--out")  # before the episodes are played, not after
    try:
        policy, config = (None, None) if args.policy == "random" else load_recording_policy(args.policy, device=args.device)
        spec = _env_spec(args, config)
        env = make_recording_env(spec)
        if policy is None:
            policy, _ = load_recording_policy("random", env, seed=seeds[0])
    except (ValueError, FileNotFoundError, KeyError) as exc:
        print(f"record: {exc}", file=sys.stderr)
        return 2
    atari = spec.kind == "atari"
    fps = args.fps or (DEFAULT_ATARI_FPS if atari else DEFAULT_ARENA_FPS)
    scale = args.scale or (DEFAULT_ATARI_SCALE if atari else DEFAULT_ARENA_SCALE)
    out = Path(args.out) if args.out else _default_out(args, spec, seeds)
    try:
        results = record(policy, env, out, seeds, spec.kind, fps, scale, args.overhead_size,
                         args.deterministic, hold_frames=int(round(args.hold * fps)))
    except ValueError as exc:
        print(f"record: {exc}", file=sys.stderr)
        return 2
    finally:
        env.close()
    for i, r in enumerate(results, 1):
        outcome = "" if r.success is None else f", success {'yes' if r.success else 'no'}"
        what = "score" if atari else "reward"
        print(f"episode {i} (seed {r.seed}): {r.steps} steps, {what} {r.reward:g}{outcome}")
    print(f"wrote {out} ({sum(r.frames for r in results)} frames, {fps:g} fps)")
    return 0
