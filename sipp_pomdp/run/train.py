"""`sipp-pomdp train`: a preset and an env -> a run directory.

    RUN/config.yaml            the fully resolved config
    RUN/provenance.yaml        the commit of the code, at every start and resume
    RUN/protocol.yaml          Atari only: the ALE protocol, backend and versions (provenance;
                               kept apart from config.yaml, which --resume compares)
    RUN/metrics.csv            one row per logging interval, keyed by iteration (x-axis: live_steps)
    RUN/tb/                    TensorBoard events of the same numbers
    RUN/checkpoints/step_*.pt  the network every train.checkpoint_every live steps
    RUN/checkpoints/latest.pt  the full training state of the newest checkpoint
    RUN/checkpoints/previous.pt  the one before it (resume falls back to it if latest.pt is corrupt)
    RUN/final.pt               the trained network
    RUN/videos/                episodes recorded with --video-every
    RUN/.lock                  locked by the one process that trains the run, and naming it: a second
                               train on the directory is refused (evaluate, record and report only read)

A run killed at any moment (even SIGKILL) continues with --resume RUN: the
training state comes back from latest.pt, rows of metrics.csv (and
TensorBoard events) written after it are dropped and written again, and the
envs start fresh episodes from new seeds (an env's mid-episode state is not
saved); a replay in progress continues from its stored step. SIGTERM or Ctrl-C stops at the
end of the current iteration with a checkpoint (exit 143 or 130), so that a stop loses at most
one iteration; a second Ctrl-C stops at once. `--resume RUN --steps N` gives the run a new budget (train longer)
unless its learning rate anneals over the old one.
"""

from __future__ import annotations

import os
import signal
import sys
import time
from pathlib import Path

import numpy as np
import torch
from tqdm import tqdm

from sipp_pomdp.agent.networks import Policy
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.arena.config import ArenaFileError, load_arena_config
from sipp_pomdp.atari import rom_id
from sipp_pomdp.envs import resolve_arena
from sipp_pomdp.gym_pixels import UnsupportedEnv, check_gym_env
from sipp_pomdp.run import provenance, rundir
from sipp_pomdp.run.demos import describe, load_episodes
from sipp_pomdp.run.config import config_diff, override_key, resolve_config, with_precision
from sipp_pomdp.run.envs import EVAL_SEED_BASE, goal_cells, make_env_fns, training_seeds
from sipp_pomdp.run.record import TrainingVideos
from sipp_pomdp.run.rundir import DEFAULT_AGENT, RunDirError, read_run_config
from sipp_pomdp.run.stop import Stopped, StopRequest
from sipp_pomdp.vector.slots import make_slots


def check_device(device: str) -> None:
    """Fail in one line on a device torch does not know or this machine lacks."""
    try:
        torch.device(device)
    except (RuntimeError, ValueError):
        raise RunDirError(f"--device {device!r}: not a torch device; expected e.g. cpu, cuda or cuda:1") from None
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise RunDirError(f"--device {device}: CUDA is not available here")


def resolve_run(env: tuple[str, str] | None, agent: str | None = None, seed: int | None = None,
                steps: int | None = None, num_envs: int | None = None, overrides: list[str] | None = None,
                device: str = "cpu", run_dir=None, resume=None,
                gym_kwargs: dict | None = None) -> tuple[dict, Path, bool]:
    """The config, run directory and resume flag of a train command. ``env`` is (kind, name) or
    None; every other None means "not given". With ``resume`` (a run directory) the given values
    must match the stored config (a new ``steps`` is a new budget); otherwise a new run."""
    if resume:
        run_dir = Path(resume)
        stored = read_run_config(run_dir)
        given = [env, agent, seed, num_envs, overrides or None, gym_kwargs]
        if any(g is not None for g in given):
            kind, name = env or (stored["env"]["kind"], stored["env"]["name"])
            if kind == "gym" and gym_kwargs is None:
                gym_kwargs = stored["env"].get("kwargs")
            asked = resolve_config(agent or stored["agent"]["name"], kind, name,
                                   stored["seed"] if seed is None else seed,
                                   stored["total_steps"], num_envs or stored["num_envs"], overrides, gym_kwargs)
            diff = config_diff(with_precision(stored, device)[0], with_precision(asked, device)[0])
            if diff:
                raise RunDirError(f"{run_dir} was trained with a different config, refusing to resume:\n  "
                                  + "\n  ".join(diff) + "\nstart a new run directory for a new config")
        if steps is not None and steps != stored["total_steps"]:
            return rundir.new_budget(stored, steps, run_dir), run_dir, True
        return stored, run_dir, True
    if env is None:
        raise RunDirError("say what to train on: --task NAME, --arena FILE, --atari GAME or --gym ID "
                          "(or --resume RUN_DIR)")
    seed = 0 if seed is None else seed
    if env[0] != "gym":  # a misspelt task or game fails before the preset is read
        check_env_name(*env)
    config = resolve_config(agent or DEFAULT_AGENT, env[0], env[1], seed, steps, num_envs, overrides, gym_kwargs)
    if env[0] == "gym":  # its spaces, with the preset's frame stack (vector envs take a stack of one)
        check_env_name(*env, gym_kwargs=gym_kwargs, frame_stack=config["env"]["frame_stack"])
    if run_dir:
        run_dir = Path(run_dir)
    else:
        env_part = override_key(*env).replace(":", "_").replace("/", "_")  # a gym 'module:Id' or 'ns/Id'
        run_dir = Path("runs") / f"{env_part}-{config['agent']['name']}-seed{seed}"
    return config, run_dir, False


def check_env_name(kind: str, name: str, gym_kwargs: dict | None = None, frame_stack: int | None = None) -> None:
    """Fail on a misspelt task or game, or a Gymnasium env of unsupported spaces, before anything is written."""
    if kind == "gym":
        try:
            check_gym_env(name, gym_kwargs, frame_stack)
        except UnsupportedEnv as exc:
            raise RunDirError(str(exc)) from None
        return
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


def tree_rss_mb(pid: int | None = None) -> float | None:
    """Resident memory of process ``pid`` (this one) and of every process below it (its env
    workers and their forkserver), in MB: the sum of their RSS from /proc, so a page two of them
    share counts twice. None where there is no /proc."""
    pid = os.getpid() if pid is None else pid
    children: dict[int, list[int]] = {}
    try:
        names = os.listdir("/proc")
    except OSError:
        return None
    for name in names:
        if name.isdigit():
            try:
                with open(f"/proc/{name}/stat") as f:
                    children.setdefault(int(f.read().rsplit(")", 1)[1].split()[1]), []).append(int(name))
            except (OSError, IndexError, ValueError):
                continue  # gone meanwhile
    pages, todo = 0, [pid]
    while todo:
        p = todo.pop()
        todo += children.get(p, [])
        try:
            with open(f"/proc/{p}/statm") as f:
                pages += int(f.read().split()[1])
        except (OSError, IndexError, ValueError):
            continue
    return pages * os.sysconf("SC_PAGE_SIZE") / 2**20 if pages else None


def train(config: dict, run_dir, device: str = "cpu", resume: bool = False, progress: bool = True,
          video_every: int = 0, env_workers: int = 0) -> dict:
    """Train until ``config['total_steps']`` live steps; returns the last metrics row. The run
    directory is locked (RUN/.lock) from the first thing to the last: RunLocked, before anything
    is written, where another process trains it."""
    lock = rundir.lock_run_dir(Path(run_dir))
    try:
        return _train(config, run_dir, device, resume, progress, video_every, env_workers)
    finally:
        lock.close()


def _train(config: dict, run_dir, device: str, resume: bool, progress: bool, video_every: int,
           env_workers: int) -> dict:
    run_dir = Path(run_dir)
    if device.startswith("cuda") and not torch.cuda.is_available():
        raise RunDirError(f"--device {device}: CUDA is not available here")
    config, why = with_precision(config, device)  # a run records fp32 or bf16, never auto
    tcfg, ppo_cfg = config["train"], config["agent"]["ppo"]
    if progress:
        print(f"sipp-pomdp train: {run_dir.name}: precision {tcfg['precision']} ({why})", file=sys.stderr)

    seed_file = config["agent"]["replay"].get("seed_episodes")  # REPLAY's recorded episodes (run/demos.py)
    demos = load_episodes(seed_file, config["env"]) if seed_file and not resume else None  # checked first
    state, restart_in_place = rundir.start(run_dir, config, resume)  # before building anything
    if state is None:
        torch.manual_seed(config["seed"])

    if state is not None and state["live_steps"] >= config["total_steps"] and (run_dir / "final.pt").exists():
        return {}  # finished already: nothing to do
    envs = make_slots(make_env_fns(config["env"], config["num_envs"]), env_workers)  # PPO owns and closes them
    ppo = PPO(envs, config["agent"], config["seed"], device, update_threads=tcfg["torch_threads"] or None,
              precision=tcfg["precision"])
    if not resume:  # the envs and network built: only now write the new run directory
        rundir.prepare_new_run_dir(run_dir, config)
    restarts, wall_time = 0, 0.0
    if state is not None:
        ppo.load_state_dict(state["ppo"])
        restarts, wall_time = state["restarts"] + 1, state["wall_time"]
    if demos is not None and state is None:  # a fresh run's buffer starts with the recorded episodes (run/demos.py)
        kept = ppo.replay.seed(demos)
        if progress:
            print(f"sipp-pomdp train: {run_dir.name}: the buffer starts with {kept} of {describe(demos)} "
                  f"from {seed_file}", file=sys.stderr)
    rundir.write_protocol_if_missing(run_dir, config, ppo.live_steps)
    provenance.record(run_dir, ppo.live_steps, ppo.iteration)
    goals = goal_cells(config["env"])  # None unless a Dict observation names a desired_goal (PointMaze)
    columns = (rundir.BASE_COLUMNS + (rundir.ARENA_COLUMNS if config["env"]["kind"] == "arena" else [])
               + (rundir.RND_COLUMNS if ppo.exploration is not None else [])
               + (rundir.GOAL_COLUMNS if goals is not None else [])
               + (rundir.SIL_COLUMNS if ppo.sil is not None else [])
               + (rundir.PRIORITY_COLUMNS if ppo.priority is not None else [])
               + (rundir.MATCH_COLUMNS if ppo.priority is not None and ppo.priority.name == "match" else []))
    if state is not None or restart_in_place:
        rundir.truncate_metrics(run_dir / "metrics.csv", columns, ppo.iteration if state is not None else -1)
    ppo.start(training_seeds(config["seed"], config["num_envs"], restarts), rnd_warm_up=state is None)
    log = rundir.MetricsLog(run_dir, columns, purge_after=ppo.live_steps if state is not None else None)

    def save_checkpoint(periodic: bool) -> None:
        rundir.save_checkpoint(ppo, config, run_dir, {"restarts": restarts, "wall_time": wall_time}, periodic)

    if state is None:  # so that a run killed before its first periodic checkpoint can resume
        save_checkpoint(periodic=False)

    videos = _training_videos(run_dir, config, video_every, ppo.live_steps) if video_every else None
    total = config["total_steps"]
    next_checkpoint = (ppo.live_steps // tcfg["checkpoint_every"] + 1) * tcfg["checkpoint_every"]
    bar = tqdm(total=total, initial=min(ppo.live_steps, total), unit="step", disable=not progress,
               dynamic_ncols=True, desc=run_dir.name)
    finished, row = [], {}
    interval_start, interval_steps, interval_wall = time.perf_counter(), 0, 0.0
    replay_fractions = []
    replayed = {"steps": 0, "logp": 0.0, "match": 0, "completed": 0, "reward": 0.0}  # this interval's replays
    stop = StopRequest(f"train: {run_dir.name}")  # SIGTERM or Ctrl-C: checkpoint at this iteration's end
    try:
        with stop:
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
                replayed["completed"] += rollout["replays_completed"]
                replayed["reward"] += rollout["replay_reward_sum"]
                interval_steps += rollout["live_steps"]
                bar.update(min(ppo.live_steps, total) - bar.n)
                if ppo.iteration % tcfg["log_every"] and ppo.live_steps < total and not stop.requested:
                    continue
                now = time.perf_counter()
                interval_wall = now - interval_start
                wall_time += interval_wall
                successes = [e["success"] for e in finished if e["success"] is not None]
                at_end = [e["success_at_end"] for e in finished if e.get("success_at_end") is not None]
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
                    "replay_match": (replayed["match"] / replayed["steps"]  # none for continuous actions (heads.py)
                                     if replayed["steps"] and not ppo.head.continuous else None),
                    # whole replays: the raw stored rewards of the replays completed in this interval, per replay
                    # (the mean stored return: 1.0 on the binary tasks; a replay cut short would show less)
                    "replays_completed": replayed["completed"],
                    "replay_reward_per_episode": (replayed["reward"] / replayed["completed"]
                                                  if replayed["completed"] else None),
                    "buffer_size": len(buffer_returns), "buffer_min_return": min(buffer_returns, default=None),
                    "buffer_mean_length": ppo.buffer.mean_length() if ppo.buffer is not None else None,
                    "buffer_mean_age": ppo.buffer.mean_age(ppo.live_steps) if ppo.buffer is not None else None,
                    "lr": lr, "wall_time": wall_time, "rss_mb": tree_rss_mb(),
                    **{k: losses[k] for k in columns if k in losses},
                }
                highest = [e["highest"] for e in finished if e.get("highest") is not None]
                if highest:  # an arena's episodes: the highest any climbed, the nearest any came (run/envs.py)
                    row["episode_highest"] = max(highest)
                    closest = [e["closest_to_goal"] for e in finished if e.get("closest_to_goal") is not None]
                    row["episode_closest"] = min(closest) if closest else None
                if at_end:  # a state env's success at the episode's last step, beside reached-at-any-step
                    row["success_at_end_rate"] = float(np.mean(at_end))
                if ppo.buffer is not None and goals is not None:  # REPLAY on a multi-goal env: the goal cells held
                    row["buffer_goals"] = goals.count(ppo.buffer.episodes)
                if "intrinsic_reward" in rollout:
                    row["intrinsic_reward"] = rollout["intrinsic_reward"]
                # MATCH's and PER's look at the row's last rollout (its stored episode, transport, draw)
                row.update({k: rollout[k] for k in rundir.PRIORITY_COLUMNS + rundir.MATCH_COLUMNS if k in rollout})
                if ppo.sil is not None:
                    row.update(sil_buffer_steps=ppo.sil.buffer.steps, sil_buffer_episodes=len(ppo.sil.buffer))
                log.write(row)
                bar.set_postfix(sps=f"{row['sps']:.0f}", success="-" if row["success_rate"] is None
                                else f"{row['success_rate']:.2f}",
                                buffer=f"{len(buffer_returns)}/{ppo.buffer.capacity}" if ppo.buffer is not None else "-")
                finished, replay_fractions, interval_steps = [], [], 0
                replayed = {"steps": 0, "logp": 0.0, "match": 0, "completed": 0, "reward": 0.0}
                if ppo.live_steps >= next_checkpoint or ppo.live_steps >= total:
                    save_checkpoint(periodic=True)
                    next_checkpoint = (ppo.live_steps // tcfg["checkpoint_every"] + 1) * tcfg["checkpoint_every"]
                elif stop.requested:
                    save_checkpoint(periodic=False)
                if stop.requested and ppo.live_steps < total:
                    break
                if videos is not None and videos.due(ppo.live_steps):
                    videos.maybe_record(Policy(ppo.model), ppo.live_steps)
                interval_start = time.perf_counter()
    finally:
        bar.close()
        log.close()
        ppo.close()
        if videos is not None:
            videos.close()
    if stop.requested and ppo.live_steps < total:
        raise Stopped(stop.signum, f"{signal.Signals(stop.signum).name}: stopped at {ppo.live_steps:,} live steps "
                                   f"with a checkpoint; `sipp-pomdp train --resume {run_dir}` goes on from there")
    rundir.save_final(ppo, config, run_dir)
    return row
