"""`sipp-pomdp train`: a preset and an env -> a run directory.

    RUN/config.yaml            the fully resolved config
    RUN/protocol.yaml          Atari only: the ALE protocol, backend and versions (provenance;
                               kept apart from config.yaml, which --resume compares)
    RUN/metrics.csv            one row per logging interval (x-axis: live_steps)
    RUN/tb/                    TensorBoard events of the same numbers
    RUN/checkpoints/step_*.pt  the network every train.checkpoint_every live steps
    RUN/checkpoints/latest.pt  the full training state of the newest checkpoint
    RUN/checkpoints/previous.pt  the one before it (resume falls back to it if latest.pt is corrupt)
    RUN/final.pt               the trained network
    RUN/videos/                episodes recorded with --video-every

A run killed at any moment (even SIGKILL) continues with --resume RUN: the
training state comes back from latest.pt, rows of metrics.csv (and
TensorBoard events) written after it are dropped and written again, and the
envs start fresh episodes from new seeds (an env's mid-episode state is not
saved). `--resume RUN --steps N` gives the run a new budget (train longer)
unless its learning rate anneals over the old one.
"""

from __future__ import annotations

import argparse
import os
import signal
import sys
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from sipp_pomdp.agent.config import ConfigError, config_diff, override_key, resolve_config, with_precision
from sipp_pomdp.agent.networks import Policy
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.arena.config import ArenaFileError, load_arena_config
from sipp_pomdp.atari import rom_id
from sipp_pomdp.envs import resolve_arena
from sipp_pomdp.run import rundir
from sipp_pomdp.run.envs import EVAL_SEED_BASE, make_env_fns, training_seeds
from sipp_pomdp.run.record import TrainingVideos
from sipp_pomdp.run.rundir import RunDirError, read_run_config


DEFAULT_AGENT = "sipp_replay"


def add_arguments(parser: argparse.ArgumentParser) -> None:
    env = parser.add_mutually_exclusive_group()
    env.add_argument("--task", help="one of the five SIPP tasks, e.g. goal, goal_tunnel")
    env.add_argument("--arena", metavar="FILE", help="an Animal-AI arena YAML file")
    env.add_argument("--atari", metavar="GAME", help="an Atari game, e.g. Gravitar")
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
                        help="processes stepping the envs; 0 = in the training process "
                             "(default: one per CPU core, at most --num-envs)")
    parser.add_argument("--video-every", type=int, default=0, metavar="N",
                        help="record an episode video into RUN/videos every N live steps (0 = never)")
    parser.add_argument("--no-progress", action="store_true", help="no progress bar")


def run(args: argparse.Namespace) -> int:
    # SIGTERM (a scheduler's stop) unwinds like Ctrl-C: env workers and logs are closed;
    # the run resumes from its last checkpoint, as after any kill
    signal.signal(signal.SIGTERM, lambda *_: sys.exit(128 + signal.SIGTERM))

    try:
        _check_device(args.device)
        if args.env_workers is not None and args.env_workers < 0:
            raise RunDirError(f"--env-workers {args.env_workers}: expected 0 (step the envs in this process) or more")
        if args.video_every < 0:
            raise RunDirError(f"--video-every {args.video_every}: expected 0 (never) or more live steps")
        config, run_dir, resume = _config_from_args(args)
        rundir.check_writable(run_dir)
        workers = args.env_workers
        if workers is None:
            workers = min(config["num_envs"], os.cpu_count() or 1) if (os.cpu_count() or 1) > 1 else 0
        train(config, run_dir, device=args.device, resume=resume, progress=not args.no_progress,
              video_every=args.video_every, env_workers=workers)
    except (ConfigError, RunDirError) as exc:
        print(f"sipp-pomdp train: error: {exc}", file=sys.stderr)
        return 2
    return 0


def _check_device(device: str) -> None:
    try:
        torch.device(device)
    except (RuntimeError, ValueError):
        raise RunDirError(f"--device {device!r}: not a torch device; expected e.g. cpu, cuda or cuda:1") from None
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise RunDirError(f"--device {device}: CUDA is not available here")


def _env_from_args(args) -> tuple[str, str] | None:
    if args.task:
        return "arena", args.task
    if args.arena:
        path = Path(args.arena)
        if not path.is_file():
            raise RunDirError(f"arena file {args.arena} does not exist")
        return "arena", str(path.resolve())
    if args.atari:
        return "atari", args.atari
    return None


def _config_from_args(args) -> tuple[dict, Path, bool]:
    env = _env_from_args(args)
    if args.resume:
        run_dir = Path(args.resume)
        stored = read_run_config(run_dir)
        given = [env, args.agent, args.seed, args.num_envs, args.set or None]
        if any(g is not None for g in given):
            kind, name = env or (stored["env"]["kind"], stored["env"]["name"])
            asked = resolve_config(args.agent or stored["agent"]["name"], kind, name,
                                   stored["seed"] if args.seed is None else args.seed,
                                   stored["total_steps"], args.num_envs or stored["num_envs"], args.set)
            diff = config_diff(with_precision(stored, args.device)[0], with_precision(asked, args.device)[0])
            if diff:
                raise RunDirError(f"{run_dir} was trained with a different config, refusing to resume:\n  "
                                  + "\n  ".join(diff) + "\nstart a new run directory for a new config")
        if args.steps is not None and args.steps != stored["total_steps"]:
            return rundir.new_budget(stored, args.steps, run_dir), run_dir, True
        return stored, run_dir, True
    if env is None:
        raise RunDirError("say what to train on: --task NAME, --arena FILE or --atari GAME (or --resume RUN_DIR)")
    _check_env_name(*env)
    agent = args.agent or DEFAULT_AGENT
    seed = 0 if args.seed is None else args.seed
    config = resolve_config(agent, env[0], env[1], seed, args.steps, args.num_envs, args.set)
    if args.run_dir:
        run_dir = Path(args.run_dir)
    else:
        run_dir = Path("runs") / f"{override_key(*env)}-{config['agent']['name']}-seed{seed}"
    return config, run_dir, False


def _check_env_name(kind: str, name: str) -> None:
    """Fail on a misspelt task or game before anything is written."""
    try:
        if kind == "arena":
            try:
                load_arena_config(resolve_arena(name))  # a bad file fails here, not in an env worker
            except ArenaFileError as exc:
                raise RunDirError(str(exc)) from None
        else:
            rom_id(name)
    except (FileNotFoundError, ValueError) as exc:
        raise RunDirError(str(exc).strip("'\"")) from None


# --------------------------------------------------------------------------- the loop


def _training_videos(run_dir: Path, config: dict, every: int, live_steps: int) -> TrainingVideos:
    """The videos of --video-every: one evaluation episode every ``every`` live steps."""
    videos = TrainingVideos(run_dir, config, every, seed=EVAL_SEED_BASE)
    videos.next_step = (live_steps // every + 1) * every  # a resumed run does not redo earlier videos
    return videos


def train(config: dict, run_dir, device: str = "cpu", resume: bool = False, progress: bool = True,
          video_every: int = 0, env_workers: int = 0) -> dict:
    """Train until ``config['total_steps']`` live steps; returns the last metrics row."""
    run_dir = Path(run_dir)
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise RunDirError(f"--device {device}: CUDA is not available here")
    config, why = with_precision(config, device)  # a run records fp32 or bf16, never auto
    tcfg, ppo_cfg = config["train"], config["agent"]["ppo"]
    if progress:
        print(f"sipp-pomdp train: {run_dir.name}: precision {tcfg['precision']} ({why})", file=sys.stderr)

    state, restart_in_place = rundir.start(run_dir, config, resume)  # before building anything
    if state is None:
        torch.manual_seed(config["seed"])

    if state is not None and state["live_steps"] >= config["total_steps"] and (run_dir / "final.pt").exists():
        return {}  # finished already: nothing to do
    ppo = PPO(make_env_fns(config["env"], config["num_envs"]), config["agent"], config["seed"], device,
              update_threads=tcfg["torch_threads"] or None, env_workers=env_workers, precision=tcfg["precision"])
    if not resume:  # the envs and network built: only now write the new run directory
        rundir.prepare_new_run_dir(run_dir, config)
    restarts, wall_time = 0, 0.0
    if state is not None:
        ppo.load_state_dict(state["ppo"])
        restarts, wall_time = state["restarts"] + 1, state["wall_time"]
    rundir.write_protocol_if_missing(run_dir, config, ppo.live_steps)
    columns = rundir.BASE_COLUMNS + (rundir.RND_COLUMNS if ppo.rnd is not None else [])
    if state is not None or restart_in_place:
        rundir.truncate_metrics(run_dir / "metrics.csv", columns, ppo.live_steps if state is not None else -1)
    ppo.start(training_seeds(config["seed"], config["num_envs"], restarts), rnd_warm_up=state is None)
    log = rundir.MetricsLog(run_dir, columns, purge_after=ppo.live_steps if state is not None else None)
    if state is None:  # so that a run killed before its first periodic checkpoint can resume
        rundir.save_checkpoint(ppo, config, run_dir, {"restarts": restarts, "wall_time": wall_time}, periodic=False)

    videos = _training_videos(run_dir, config, video_every, ppo.live_steps) if video_every else None
    total = config["total_steps"]
    next_checkpoint = (ppo.live_steps // tcfg["checkpoint_every"] + 1) * tcfg["checkpoint_every"]
    bar = tqdm(total=total, initial=min(ppo.live_steps, total), unit="step", disable=not progress,
               dynamic_ncols=True, desc=run_dir.name)
    finished, row = [], {}
    interval_start, interval_steps, interval_wall = time.perf_counter(), 0, 0.0
    replay_fractions = []
    replayed = {"steps": 0, "logp": 0.0, "match": 0}  # this interval's replayed steps, for imitation diagnostics
    try:
        while ppo.live_steps < total:
            lr = ppo_cfg["lr"] * (max(0.0, 1.0 - ppo.live_steps / total) if ppo_cfg["anneal_lr"] else 1.0)
            ppo.set_learning_rate(lr)

            rollout = ppo.collect()           # 1. collect (live and replayed steps)
            ppo.compute_advantages()          # 2. advantages (GAE)
            losses = ppo.update()             # 3. PPO update

            finished += rollout["finished"]
            replay_fractions.append(rollout["replay_fraction"])
            replayed["steps"] += rollout["replayed_steps"]
            replayed["logp"] += rollout["replay_logp_sum"]
            replayed["match"] += rollout["replay_match_sum"]
            interval_steps += rollout["live_steps"]
            bar.update(min(ppo.live_steps, total) - bar.n)
            if ppo.iteration % tcfg["log_every"] and ppo.live_steps < total:
                continue
            now = time.perf_counter()
            interval_wall = now - interval_start
            wall_time += interval_wall
            successes = [e["success"] for e in finished if e["success"] is not None]
            buffer_returns = ppo.buffer.returns() if ppo.buffer is not None else []
            row = {
                "live_steps": ppo.live_steps, "replayed_steps": ppo.replayed_steps, "iteration": ppo.iteration,
                "episodes": ppo.episodes, "new_episodes": len(finished),
                "success_rate": float(np.mean(successes)) if successes else None,
                "episode_return": float(np.mean([e["return"] for e in finished])) if finished else None,
                "episode_length": float(np.mean([e["length"] for e in finished])) if finished else None,
                "sps": interval_steps / interval_wall if interval_wall > 0 else None,
                "replay_fraction": float(np.mean(replay_fractions)),
                # mean log-probability of the replayed actions under the policy that collected them, and the
                # share of them it would have chosen greedily: is REPLAY being imitated?
                "replay_logp": replayed["logp"] / replayed["steps"] if replayed["steps"] else None,
                "replay_match": replayed["match"] / replayed["steps"] if replayed["steps"] else None,
                "buffer_size": len(buffer_returns), "buffer_min_return": min(buffer_returns, default=None),
                "lr": lr, "wall_time": wall_time,
                **{k: losses[k] for k in columns if k in losses},
            }
            if "intrinsic_reward" in rollout:
                row["intrinsic_reward"] = rollout["intrinsic_reward"]
            log.write(row)
            bar.set_postfix(sps=f"{row['sps']:.0f}", success="-" if row["success_rate"] is None
                            else f"{row['success_rate']:.2f}",
                            buffer=f"{len(buffer_returns)}/{ppo.buffer.capacity}" if ppo.buffer is not None else "-")
            finished, replay_fractions, interval_steps = [], [], 0
            replayed = {"steps": 0, "logp": 0.0, "match": 0}
            if ppo.live_steps >= next_checkpoint or ppo.live_steps >= total:
                rundir.save_checkpoint(ppo, config, run_dir, {"restarts": restarts, "wall_time": wall_time}, periodic=True)
                next_checkpoint = (ppo.live_steps // tcfg["checkpoint_every"] + 1) * tcfg["checkpoint_every"]
            if videos is not None and videos.due(ppo.live_steps):
                videos.maybe_record(Policy(ppo.model), ppo.live_steps)
            interval_start = time.perf_counter()
    finally:
        bar.close()
        log.close()
        ppo.close()
        if videos is not None:
            videos.close()
    rundir.save_final(ppo, config, run_dir)
    return row
