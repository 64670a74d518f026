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
import csv
import os
import sys
import time
from pathlib import Path

BASE_COLUMNS = [
    "live_steps", "replayed_steps", "iteration", "episodes", "new_episodes", "success_rate", "episode_return",
    "episode_length", "sps", "replay_fraction", "buffer_size", "buffer_min_return", "lr", "loss", "policy_loss",
    "value_loss", "entropy", "approx_kl", "clip_fraction", "grad_norm", "explained_variance", "wall_time",
    "replay_logp", "replay_match",
]
RND_COLUMNS = ["intrinsic_reward", "value_loss_int", "rnd_loss"]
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
    import signal

    from sipp_pomdp.agent.config import ConfigError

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
        _check_writable(run_dir)
        workers = args.env_workers
        if workers is None:
            workers = min(config["num_envs"], os.cpu_count() or 1) if (os.cpu_count() or 1) > 1 else 0
        train(config, run_dir, device=args.device, resume=resume, progress=not args.no_progress,
              video_every=args.video_every, env_workers=workers)
    except (ConfigError, RunDirError) as exc:
        print(f"sipp-pomdp train: error: {exc}", file=sys.stderr)
        return 2
    return 0


class RunDirError(RuntimeError):
    """A run directory that cannot be started or resumed as asked."""


def _check_device(device: str) -> None:
    import torch

    try:
        torch.device(device)
    except (RuntimeError, ValueError):
        raise RunDirError(f"--device {device!r}: not a torch device; expected e.g. cpu, cuda or cuda:1") from None
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise RunDirError(f"--device {device}: CUDA is not available here")


def _check_writable(run_dir: Path) -> None:
    """Fail before building anything if the run directory (or the folder it goes in) cannot be written."""
    folder = Path(run_dir).absolute()
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise RunDirError(f"run directory {run_dir}: {folder} is not a folder")
    from sipp_pomdp.cli import writable_folder_problem

    checkpoints = Path(run_dir) / "checkpoints"
    problem = writable_folder_problem(checkpoints if checkpoints.is_dir() else folder)
    if problem:
        raise RunDirError(f"run directory {run_dir}: {problem}")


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
    from sipp_pomdp.agent.config import config_diff, override_key, resolve_config, with_precision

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
            return _new_budget(stored, args.steps, run_dir), run_dir, True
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
            from sipp_pomdp.arena.config import ArenaFileError, load_arena_config
            from sipp_pomdp.envs import resolve_arena

            try:
                load_arena_config(resolve_arena(name))  # a bad file fails here, not in an env worker
            except ArenaFileError as exc:
                raise RunDirError(str(exc)) from None
        else:
            from sipp_pomdp.atari import rom_id

            rom_id(name)
    except (FileNotFoundError, ValueError) as exc:
        raise RunDirError(str(exc).strip("'\"")) from None


def _new_budget(stored: dict, steps: int, run_dir: Path) -> dict:
    """``--resume RUN --steps N``: the run's config with a new live-step budget (train longer).

    Only the budget may change, and only where it shapes nothing already
    trained: with learning-rate annealing the schedule so far depends on it."""
    from sipp_pomdp.agent.config import validate

    if stored["agent"]["ppo"].get("anneal_lr"):
        raise RunDirError(f"{run_dir} anneals its learning rate over total_steps={stored['total_steps']}, so a new "
                          "budget would change the schedule it has followed; start a new run directory instead")
    config = {**stored, "total_steps": int(steps)}
    validate(config)  # the checks a new run's budget gets (a positive total_steps)
    return config


def _same_but_budget(a: dict, b: dict) -> list[str]:
    """config_diff, ignoring total_steps (which --resume --steps may change); a config from
    before train.precision existed counts as fp32, the precision it trained in."""
    from sipp_pomdp.agent.config import config_diff, with_precision

    a, b = with_precision(a, "cpu")[0], with_precision(b, "cpu")[0]
    return config_diff({**a, "total_steps": None}, {**b, "total_steps": None})


def _record_budget(run_dir: Path, stored: dict, config: dict, live_steps: int) -> None:
    """Write a changed budget into config.yaml; a final.pt from the old budget is final no more
    (its weights stay in the step checkpoint written at the same step)."""
    from sipp_pomdp.agent.checkpoint import atomic_write_text
    from sipp_pomdp.agent.config import dump

    if config["total_steps"] == stored["total_steps"]:
        return
    atomic_write_text(run_dir / "config.yaml", dump(config))
    final = run_dir / "final.pt"
    if live_steps < config["total_steps"] and final.exists():
        final.unlink()
    print(f"sipp-pomdp train: {run_dir}: budget {stored['total_steps']} -> {config['total_steps']} live steps "
          f"(at {live_steps})", file=sys.stderr)


def read_run_config(run_dir: Path) -> dict:
    import yaml

    path = Path(run_dir) / "config.yaml"
    if not path.is_file():
        raise RunDirError(f"{run_dir} is not a run directory (no config.yaml)")
    with open(path) as f:
        return yaml.safe_load(f)


# --------------------------------------------------------------------------- run directory


def _refuse_existing_run_dir(run_dir: Path) -> None:
    if run_dir.exists() and any(run_dir.iterdir()):
        hint = " (continue it with --resume)" if (run_dir / "config.yaml").exists() else ""
        raise RunDirError(f"run directory {run_dir} already exists and is not empty{hint}")


def _prepare_new_run_dir(run_dir: Path, config: dict) -> None:
    from sipp_pomdp.agent.checkpoint import atomic_write_text
    from sipp_pomdp.agent.config import dump

    _refuse_existing_run_dir(run_dir)
    (run_dir / "checkpoints").mkdir(parents=True, exist_ok=True)
    (run_dir / "videos").mkdir(exist_ok=True)
    atomic_write_text(run_dir / "config.yaml", dump(config))


def _write_protocol_if_missing(run_dir: Path, config: dict, live_steps: int) -> None:
    """Atari runs: RUN/protocol.yaml, how the envs play the game (sipp_pomdp.atari.protocol_record),
    read from a freshly built env. Written once, atomically; a run from before this file existed
    gets it on its next resume, with a note saying so."""
    if config["env"]["kind"] != "atari" or (run_dir / "protocol.yaml").exists():
        return
    import yaml

    from sipp_pomdp.agent.checkpoint import atomic_write_text
    from sipp_pomdp.agent.environments import make_env
    from sipp_pomdp.atari import protocol_record

    env = make_env(config["env"])
    try:
        record = protocol_record(env)
    finally:
        env.close()
    record["recorded"] = ("when the run started" if live_steps == 0 else
                          f"on resume at live step {live_steps}: the run predates protocol.yaml, so this is "
                          "the protocol of the code that resumed it")
    header = "# The Atari protocol of this run's envs (provenance only: --resume compares config.yaml)\n"
    atomic_write_text(run_dir / "protocol.yaml", header + yaml.safe_dump(record, sort_keys=False))


def _truncate_metrics(path: Path, columns: list[str], live_steps: int) -> None:
    """Keep the complete rows up to the checkpoint's live step; drop the rest
    (rows written after the checkpoint, or one cut short by a kill).

    A file written by an older version, whose columns are a subset of today's,
    is carried over column by column (the new columns empty in its old rows),
    so an old run resumes; any other header is refused."""
    from sipp_pomdp.agent.checkpoint import atomic_write_text

    rows = []
    if path.exists():
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None) or columns
            if not set(header) <= set(columns) or header[0] != columns[0]:
                raise RunDirError(f"{path} has columns {header}, expected {columns}")
            for row in reader:
                if len(row) != len(header):
                    continue
                try:
                    if int(row[0]) <= live_steps:
                        by_name = dict(zip(header, row))
                        rows.append([by_name.get(c, "") for c in columns])
                except ValueError:
                    continue
    lines = [",".join(columns)] + [",".join(r) for r in rows]
    atomic_write_text(path, "\n".join(lines) + "\n")


class MetricsLog:
    """metrics.csv (appended and fsynced row by row) and TensorBoard, same numbers."""

    def __init__(self, run_dir: Path, columns: list[str], purge_after: int | None):
        from torch.utils.tensorboard import SummaryWriter

        self.columns = columns
        path = run_dir / "metrics.csv"
        if not path.exists():
            _truncate_metrics(path, columns, -1)  # header only
        self.file = open(path, "a", newline="")
        self.tb = SummaryWriter(str(run_dir / "tb"), purge_step=None if purge_after is None else purge_after + 1)

    def write(self, row: dict) -> None:
        unknown = set(row) - set(self.columns)
        if unknown:
            raise KeyError(f"metrics not in the columns: {sorted(unknown)}")
        self.file.write(",".join(_fmt(row.get(c)) for c in self.columns) + "\n")
        self.file.flush()
        os.fsync(self.file.fileno())
        for key, value in row.items():
            if key != "live_steps" and isinstance(value, (int, float)) and value == value:
                self.tb.add_scalar(f"train/{key}", value, row["live_steps"])
        self.tb.flush()

    def close(self) -> None:
        self.file.close()
        self.tb.close()


def _fmt(value) -> str:
    if value is None:
        return ""
    if isinstance(value, float):
        return "" if value != value else f"{value:.6g}"
    return str(value)


# --------------------------------------------------------------------------- the loop


def _checkpoint(ppo, config: dict, run_dir: Path, extra: dict, periodic: bool) -> None:
    from sipp_pomdp.agent import checkpoint

    meta = {"format": checkpoint.FORMAT, "config": config, "obs_shape": list(ppo.obs_shape),
            "num_actions": ppo.model.num_actions, "intrinsic_value": ppo.rnd is not None,
            "live_steps": ppo.live_steps, **extra}
    if periodic:
        checkpoint.save({**meta, "kind": "model", "model": ppo.model.state_dict()},
                        run_dir / "checkpoints" / f"step_{ppo.live_steps:09d}.pt")
    checkpoint.save({**meta, "kind": "training_state", "ppo": ppo.state_dict()},
                    run_dir / "checkpoints" / "latest.pt", keep_previous=run_dir / "checkpoints" / "previous.pt")


def _training_videos(run_dir: Path, config: dict, every: int, live_steps: int):
    """sipp_pomdp.video.TrainingVideos for --video-every, or None if the module is missing."""
    import importlib.util

    if importlib.util.find_spec("sipp_pomdp.video") is None:
        print("sipp-pomdp train: --video-every ignored: sipp_pomdp.video is not installed", file=sys.stderr)
        return None
    from sipp_pomdp.agent.environments import EVAL_SEED_BASE
    from sipp_pomdp.video import TrainingVideos

    videos = TrainingVideos(run_dir, config, every, seed=EVAL_SEED_BASE)
    videos.next_step = (live_steps // every + 1) * every  # a resumed run does not redo earlier videos
    return videos


def train(config: dict, run_dir, device: str = "cpu", resume: bool = False, progress: bool = True,
          video_every: int = 0, env_workers: int = 0) -> dict:
    """Train until ``config['total_steps']`` live steps; returns the last metrics row."""
    import numpy as np
    import torch
    from tqdm import tqdm

    from sipp_pomdp.agent import checkpoint
    from sipp_pomdp.agent.environments import make_env_fns, training_seeds
    from sipp_pomdp.agent.ppo import PPO

    from sipp_pomdp.agent.config import with_precision

    run_dir = Path(run_dir)
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise RunDirError(f"--device {device}: CUDA is not available here")
    config, why = with_precision(config, device)  # a run records fp32 or bf16, never auto
    tcfg, ppo_cfg = config["train"], config["agent"]["ppo"]
    if progress:
        print(f"sipp-pomdp train: {run_dir.name}: precision {tcfg['precision']} ({why})", file=sys.stderr)

    state = None
    restart_in_place = resume and not checkpoint.training_state_exists(run_dir / "checkpoints")
    if restart_in_place:  # killed before its first checkpoint, so before any metrics row: start over
        stored = read_run_config(run_dir)
        if _same_but_budget(stored, config):
            raise RunDirError(f"{run_dir}: config.yaml differs from the config to resume")
        _record_budget(run_dir, stored, config, 0)
        (run_dir / "checkpoints").mkdir(exist_ok=True)
        (run_dir / "videos").mkdir(exist_ok=True)
        torch.manual_seed(config["seed"])
    elif resume:
        stored = read_run_config(run_dir)
        state = checkpoint.load_training_state(
            run_dir / "checkpoints", say=lambda m: print(f"sipp-pomdp train: {m}", file=sys.stderr))
        # the budget may differ: --resume --steps changes it, and a run killed after it did so
        # still has the old budget in its last checkpoint
        diff = _same_but_budget(stored, state["config"]) or _same_but_budget(stored, config)
        if diff:
            raise RunDirError(f"{run_dir}: the checkpoint's config differs from config.yaml:\n  " + "\n  ".join(diff))
        _record_budget(run_dir, stored, config, state["live_steps"])
        for stray in (run_dir / "checkpoints").glob(".*.tmp*"):  # a checkpoint cut short by a kill
            stray.unlink()
    else:
        _refuse_existing_run_dir(run_dir)  # before building anything
        torch.manual_seed(config["seed"])

    if state is not None and state["live_steps"] >= config["total_steps"] and (run_dir / "final.pt").exists():
        return {}  # finished already: nothing to do
    ppo = PPO(make_env_fns(config["env"], config["num_envs"]), config["agent"], config["seed"], device,
              update_threads=tcfg["torch_threads"] or None, env_workers=env_workers, precision=tcfg["precision"])
    if not resume:  # the envs and network built: only now write the new run directory
        _prepare_new_run_dir(run_dir, config)
    restarts, wall_time = 0, 0.0
    if state is not None:
        ppo.load_state_dict(state["ppo"])
        restarts, wall_time = state["restarts"] + 1, state["wall_time"]
    _write_protocol_if_missing(run_dir, config, ppo.live_steps)
    columns = BASE_COLUMNS + (RND_COLUMNS if ppo.rnd is not None else [])
    if state is not None or restart_in_place:
        _truncate_metrics(run_dir / "metrics.csv", columns, ppo.live_steps if state is not None else -1)
    ppo.start(training_seeds(config["seed"], config["num_envs"], restarts), rnd_warm_up=state is None)
    log = MetricsLog(run_dir, columns, purge_after=ppo.live_steps if state is not None else None)
    if state is None:  # so that a run killed before its first periodic checkpoint can resume
        _checkpoint(ppo, config, run_dir, {"restarts": restarts, "wall_time": wall_time}, periodic=False)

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
                _checkpoint(ppo, config, run_dir, {"restarts": restarts, "wall_time": wall_time}, periodic=True)
                next_checkpoint = (ppo.live_steps // tcfg["checkpoint_every"] + 1) * tcfg["checkpoint_every"]
            if videos is not None and videos.due(ppo.live_steps):
                from sipp_pomdp.agent.networks import Policy

                videos.maybe_record(Policy(ppo.model), ppo.live_steps)
            interval_start = time.perf_counter()
    finally:
        bar.close()
        log.close()
        ppo.close()
        if videos is not None:
            videos.close()
    checkpoint.save({"format": checkpoint.FORMAT, "kind": "model", "config": config,
                     "obs_shape": list(ppo.obs_shape), "num_actions": ppo.model.num_actions,
                     "intrinsic_value": ppo.rnd is not None, "live_steps": ppo.live_steps,
                     "model": ppo.model.state_dict()}, run_dir / "final.pt")
    return row
