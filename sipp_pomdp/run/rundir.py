"""Run directories: what is in one, and the rules for starting and resuming it.

The layout is described in sipp_pomdp.run.train. Every file here is written
through sipp_pomdp.files (never half-written) except metrics.csv, which is
appended and fsynced row by row and cut back to the checkpoint on resume.
"""

from __future__ import annotations

import csv
import fcntl
import os
import socket
import sys
import time
from pathlib import Path

import yaml

from sipp_pomdp.agent import checkpoint
from sipp_pomdp.atari import protocol_record
from sipp_pomdp.files import atomic_write, writable_folder_problem
from sipp_pomdp.run.config import config_diff, dump, upgraded, validate, with_precision
from sipp_pomdp.run.envs import make_env

DEFAULT_AGENT = "sipp_replay"  # the preset of a new run that names none

BASE_COLUMNS = [
    "live_steps", "replayed_steps", "iteration", "episodes", "new_episodes", "success_rate", "episode_return",
    "episode_length", "sps", "replay_fraction", "buffer_size", "buffer_min_return", "lr", "loss", "policy_loss",
    "value_loss", "entropy", "approx_kl", "clip_fraction", "grad_norm", "explained_variance", "wall_time",
    "replay_logp", "replay_match", "replays_completed", "replay_reward_per_episode", "buffer_mean_length",
    "buffer_mean_age", "rss_mb",
]
#: the column that keys metrics.csv's rows: a rollout whose every slot replays adds no live steps,
#: so two rows may share live_steps, never an iteration
KEY_COLUMN = "iteration"
#: on the arenas: the greatest height any of the row's finished episodes reached, and the least distance
#: any came to a goal (arena units; sipp_pomdp.run.envs.EpisodeApproach)
ARENA_COLUMNS = ["episode_highest", "episode_closest"]
RND_COLUMNS = ["intrinsic_reward", "value_loss_int", "rnd_loss"]
#: with SIL: its buffer (steps, episodes), the SIL updates of the row's iteration (none until it holds more
#: than sil.min_steps steps), the share of their sampled steps with R > V (clip(R - V, 0, 1) > 0) and their losses
SIL_COLUMNS = ["sil_buffer_steps", "sil_buffer_episodes", "sil_updates", "sil_positive_share", "sil_policy_loss",
               "sil_value_loss", "sil_entropy"]
#: on an env whose Dict observation names a desired_goal (PointMaze): the success at an episode's last step
#: beside success_rate's reached-at-any-step (sipp_pomdp.gym_state), and with REPLAY the distinct goals its
#: stored episodes hold (top-L by return on a multi-goal maze may keep only the easy goals)
GOAL_COLUMNS = ["success_at_end_rate", "buffer_goals"]
#: with MATCH or PER-PPO: the share of the update's epochs drawn by priority and the draw's effective sample
#: size over the batch (1 = uniform; sipp_pomdp.agent.priority)
PRIORITY_COLUMNS = ["priority_epochs", "priority_ess"]
#: with MATCH: the stored episode's return, age (live steps since stored) and length, the rollout's transport
#: cost to it, Sinkhorn's iterations and seconds (sipp_pomdp.agent.match)
MATCH_COLUMNS = ["match_return", "match_age", "match_length", "match_ot_cost", "match_sinkhorn_iters",
                 "match_sinkhorn_seconds"]

class RunDirError(RuntimeError):
    """A run directory that cannot be started or resumed as asked."""



def check_writable(run_dir: Path) -> None:
    """Fail before building anything if the run directory (or the folder it goes in) cannot be written."""
    folder = Path(run_dir).absolute()
    while not folder.exists() and folder != folder.parent:
        folder = folder.parent
    if not folder.is_dir():
        raise RunDirError(f"run directory {run_dir}: {folder} is not a folder")
    checkpoints = Path(run_dir) / "checkpoints"
    problem = writable_folder_problem(checkpoints if checkpoints.is_dir() else folder)
    if problem:
        raise RunDirError(f"run directory {run_dir}: {problem}")



LOCK_FILE = ".lock"  # RUN/.lock: flock-ed by the one process training the run, and holding its PID
LOCK_WAIT = 1.0  # seconds a train tries for the lock: lock_holder holds it for a moment when it looks


class RunLocked(RunDirError):
    """Another process is training this run directory."""


def lock_run_dir(run_dir: Path):
    """Take RUN/.lock for as long as this process trains the run: the open lock file, which
    releases it when closed. An OS lock (flock), which the kernel drops when its process dies,
    however it dies, so a run killed with kill -9 leaves nothing stale. The file holds the
    holder's PID and host, which RunLocked names."""
    run_dir = Path(run_dir)
    try:
        run_dir.mkdir(parents=True, exist_ok=True)
        f = os.fdopen(os.open(run_dir / LOCK_FILE, os.O_RDWR | os.O_CREAT, 0o644), "r+")
    except OSError as exc:
        raise RunDirError(f"run directory {run_dir}: cannot open {LOCK_FILE} in it: {exc.strerror or exc}") from None
    deadline = time.monotonic() + LOCK_WAIT
    while True:
        try:
            fcntl.flock(f, fcntl.LOCK_EX | fcntl.LOCK_NB)
            break
        except BlockingIOError:
            if time.monotonic() > deadline:
                holder = _holder(f)
                f.close()
                raise RunLocked(f"{run_dir} is being trained by another process ({holder}); "
                                "one process writes a run directory at a time") from None
            time.sleep(0.05)
    f.seek(0)
    f.truncate()
    f.write(f"{os.getpid()} {socket.gethostname()}\n")
    f.flush()
    return f


def lock_holder(run_dir: Path) -> str | None:
    """Who trains RUN, as "PID N" (with "on HOST" for another host), or None where no process
    holds RUN/.lock. It only looks: a shared lock for a moment, which never blocks a train."""
    try:
        f = open(Path(run_dir) / LOCK_FILE)
    except OSError:
        return None
    with f:
        try:
            fcntl.flock(f, fcntl.LOCK_SH | fcntl.LOCK_NB)
        except BlockingIOError:
            return _holder(f)
        fcntl.flock(f, fcntl.LOCK_UN)
        return None


def _holder(f) -> str:
    f.seek(0)
    pid, _, host = f.read(200).strip().partition(" ")
    if not pid:
        return "PID unknown"
    return f"PID {pid}" if host in ("", socket.gethostname()) else f"PID {pid} on {host}"


def new_budget(stored: dict, steps: int, run_dir: Path) -> dict:
    """``--resume RUN --steps N``: the run's config with a new live-step budget (train longer).

    Only the budget may change, and only where it shapes nothing already
    trained: with learning-rate annealing the schedule so far depends on it."""
    if stored["agent"]["ppo"].get("anneal_lr"):
        raise RunDirError(f"{run_dir} anneals its learning rate over total_steps={stored['total_steps']}, so a new "
                          "budget would change the schedule it has followed; start a new run directory instead")
    config = {**stored, "total_steps": int(steps)}
    validate(config)  # the checks a new run's budget gets (a positive total_steps)
    return config


def same_but_budget(a: dict, b: dict) -> list[str]:
    """config_diff, ignoring total_steps (which --resume --steps may change); a config from
    before train.precision existed counts as fp32, the precision it trained in, and one from
    before an agent section existed as having it off (run.config.upgraded)."""
    a, b = with_precision(upgraded(a), "cpu")[0], with_precision(upgraded(b), "cpu")[0]
    return config_diff({**a, "total_steps": None}, {**b, "total_steps": None})


def record_budget(run_dir: Path, stored: dict, config: dict, live_steps: int) -> None:
    """Write a changed budget into config.yaml; a final.pt from the old budget is final no more
    (its weights stay in the step checkpoint written at the same step)."""
    if config["total_steps"] == stored["total_steps"]:
        return
    atomic_write(run_dir / "config.yaml", dump(config))
    final = run_dir / "final.pt"
    if live_steps < config["total_steps"] and final.exists():
        final.unlink()
    print(f"sipp-pomdp train: {run_dir}: budget {stored['total_steps']} -> {config['total_steps']} live steps "
          f"(at {live_steps})", file=sys.stderr)


def read_run_config(run_dir: Path) -> dict:
    """A run's config.yaml, with the agent sections it predates added as off (run.config.upgraded)."""
    path = Path(run_dir) / "config.yaml"
    if not path.is_file():
        raise RunDirError(f"{run_dir} is not a run directory (no config.yaml)")
    with open(path) as f:
        return upgraded(yaml.safe_load(f))



def refuse_existing_run_dir(run_dir: Path) -> None:
    if run_dir.exists() and any(p.name != LOCK_FILE for p in run_dir.iterdir()):
        hint = " (continue it with --resume)" if (run_dir / "config.yaml").exists() else ""
        raise RunDirError(f"run directory {run_dir} already exists and is not empty{hint}")


def prepare_new_run_dir(run_dir: Path, config: dict) -> None:
    refuse_existing_run_dir(run_dir)
    (run_dir / "checkpoints").mkdir(parents=True, exist_ok=True)
    (run_dir / "videos").mkdir(exist_ok=True)
    atomic_write(run_dir / "config.yaml", dump(config))


def write_protocol_if_missing(run_dir: Path, config: dict, live_steps: int) -> None:
    """Atari runs: RUN/protocol.yaml, how the envs play the game (sipp_pomdp.atari.protocol_record),
    read from a freshly built env. Written once, atomically; a run from before this file existed
    gets it on its next resume, with a note saying so."""
    if config["env"]["kind"] != "atari" or (run_dir / "protocol.yaml").exists():
        return
    env = make_env(config["env"])
    try:
        record = protocol_record(env)
    finally:
        env.close()
    record["recorded"] = ("when the run started" if live_steps == 0 else
                          f"on resume at live step {live_steps}: the run predates protocol.yaml, so this is "
                          "the protocol of the code that resumed it")
    header = "# The Atari protocol of this run's envs (provenance only: --resume compares config.yaml)\n"
    atomic_write(run_dir / "protocol.yaml", header + yaml.safe_dump(record, sort_keys=False))


def truncate_metrics(path: Path, columns: list[str], iteration: int) -> None:
    """Keep the complete rows up to the checkpoint's iteration; drop the rest
    (rows written after the checkpoint, or one cut short by a kill). Rows are
    keyed by ``iteration``, not live steps: rollouts that only replay add
    none, so rows after the checkpoint may repeat its live step.

    A file written by an older version, whose columns are a subset of today's,
    is carried over column by column (the new columns empty in its old rows),
    so an old run resumes; any other header is refused."""
    rows = []
    if path.exists():
        with open(path, newline="") as f:
            reader = csv.reader(f)
            header = next(reader, None) or columns
            if not set(header) <= set(columns) or header[0] != columns[0] or KEY_COLUMN not in header:
                raise RunDirError(f"{path} has columns {header}, expected {columns}")
            key = header.index(KEY_COLUMN)
            for row in reader:
                if len(row) != len(header):
                    continue
                try:
                    if int(row[key]) <= iteration:
                        by_name = dict(zip(header, row))
                        rows.append([by_name.get(c, "") for c in columns])
                except ValueError:
                    continue
    lines = [",".join(columns)] + [",".join(r) for r in rows]
    atomic_write(path, "\n".join(lines) + "\n")


class MetricsLog:
    """metrics.csv (appended and fsynced row by row) and TensorBoard, same numbers."""

    def __init__(self, run_dir: Path, columns: list[str], purge_after: int | None):
        from torch.utils.tensorboard import SummaryWriter  # torch: sweep reads run directories without it

        self.columns = columns
        path = run_dir / "metrics.csv"
        if not path.exists():
            truncate_metrics(path, columns, -1)  # header only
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


def start(run_dir: Path, config: dict, resume: bool) -> tuple[dict | None, bool]:
    """The resume rules, before anything is built: (training state or None, restart_in_place).

    A new run refuses a non-empty directory. A resumed run reads its newest readable
    training state, whose config must match config.yaml but for the budget; one killed
    before its first checkpoint (so before any metrics row) restarts in place."""
    if not resume:
        refuse_existing_run_dir(run_dir)
        return None, False
    stored = read_run_config(run_dir)
    if not checkpoint.training_state_exists(run_dir / "checkpoints"):
        if same_but_budget(stored, config):
            raise RunDirError(f"{run_dir}: config.yaml differs from the config to resume")
        record_budget(run_dir, stored, config, 0)
        (run_dir / "checkpoints").mkdir(exist_ok=True)
        (run_dir / "videos").mkdir(exist_ok=True)
        return None, True
    state = checkpoint.load_training_state(
        run_dir / "checkpoints", say=lambda m: print(f"sipp-pomdp train: {m}", file=sys.stderr))
    # the budget may differ: --resume --steps changes it, and a run killed after it did so
    # still has the old budget in its last checkpoint
    diff = same_but_budget(stored, state["config"]) or same_but_budget(stored, config)
    if diff:
        raise RunDirError(f"{run_dir}: the checkpoint's config differs from config.yaml:\n  " + "\n  ".join(diff))
    record_budget(run_dir, stored, config, state["live_steps"])
    for stray in (run_dir / "checkpoints").glob(".*.tmp*"):  # a checkpoint cut short by a kill
        stray.unlink()
    return state, False


def _model_meta(ppo, config: dict) -> dict:
    """What every checkpoint says besides its tensors: enough to rebuild the network and its run."""
    from sipp_pomdp.agent.heads import action_space_spec  # here: heads imports torch

    meta = {"format": checkpoint.FORMAT, "config": config, "obs_shape": list(ppo.obs_shape),
            "obs_dtype": str(ppo.envs.single_observation_space.dtype),
            "action_space": action_space_spec(ppo.envs.single_action_space),
            "intrinsic_value": ppo.exploration is not None, "live_steps": ppo.live_steps}
    if not ppo.head.continuous:
        meta["num_actions"] = ppo.head.num_actions  # what checkpoints from before action_space named
    return meta


def save_checkpoint(ppo, config: dict, run_dir: Path, extra: dict, periodic: bool) -> None:
    """checkpoints/latest.pt (the full training state; the one before becomes previous.pt) and,
    when ``periodic``, the network alone in checkpoints/step_*.pt."""
    meta = {**_model_meta(ppo, config), **extra}
    if periodic:
        checkpoint.save({**meta, "kind": "model", "model": ppo.model.state_dict()},
                        run_dir / "checkpoints" / f"step_{ppo.live_steps:09d}.pt")
    checkpoint.save({**meta, "kind": "training_state", "ppo": ppo.state_dict()},
                    run_dir / "checkpoints" / "latest.pt", keep_previous=run_dir / "checkpoints" / "previous.pt")


def save_final(ppo, config: dict, run_dir: Path) -> None:
    """final.pt: the trained network."""
    checkpoint.save({**_model_meta(ppo, config), "kind": "model", "model": ppo.model.state_dict()},
                    run_dir / "final.pt")
