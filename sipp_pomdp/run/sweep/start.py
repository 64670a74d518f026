"""Starting one cell's `sipp-pomdp train` process, as both backends do (pinned, logged to
OUT/logs/RUN.log, stopped if the sweep dies), and the ``Stop`` that SIGTERM raises."""

from __future__ import annotations

import ctypes
import os
import signal
import socket
import subprocess
import sys
import time

from sipp_pomdp.run.sweep.grid import Cell
from sipp_pomdp.vector.slots import default_env_workers


def _child_setup(cores: list[int] | None) -> None:
    """In the train process, before exec: pin it (its threads and env workers inherit the pinning,
    and train.torch_threads=0 then means these cores), and have it stopped if the sweep dies."""
    if cores is not None:
        os.sched_setaffinity(0, cores)
    try:
        ctypes.CDLL("libc.so.6", use_errno=True).prctl(1, signal.SIGTERM)  # PR_SET_PDEATHSIG
    except (OSError, AttributeError):
        pass


def start_train(cell: Cell, cpus: int, cores: list[int] | None, gpus: str | None, device: str) -> subprocess.Popen:
    """`python -m sipp_pomdp train ...` for one cell, its output appended to OUT/logs/RUN.log."""
    log_dir = cell.run_dir.parent / "logs"
    log_dir.mkdir(parents=True, exist_ok=True)
    env = {**os.environ, "OMP_NUM_THREADS": str(cpus)}
    if gpus is not None:
        env["CUDA_VISIBLE_DEVICES"] = gpus
    argv = cell.train_argv(default_env_workers(cell.config["num_envs"], cpus), device)
    with open(log_dir / f"{cell.name}.log", "ab") as log:
        log.write(f"\n$ sipp-pomdp train {' '.join(argv)}  # {time.strftime('%Y-%m-%d %H:%M:%S')} "
                  f"on {socket.gethostname()}\n".encode())
        log.flush()
        return subprocess.Popen([sys.executable, "-m", "sipp_pomdp", "train", *argv], stdout=log,
                                stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL, env=env,
                                preexec_fn=lambda: _child_setup(cores))


def log_tail(cell: Cell, lines: int = 3) -> str:
    try:
        text = (cell.run_dir.parent / "logs" / f"{cell.name}.log").read_text(errors="replace")
    except OSError:
        return ""
    return " | ".join(ln.strip() for ln in text.strip().splitlines()[-lines:])


# seconds a stopped train is given to finish its iteration and write its checkpoint (run/stop.py)
# before it is killed: an iteration of 1024 steps took 5-50 s on a 2-core AVX2 CPU
STOP_WAIT = 120.0


class Stop(Exception):
    """SIGTERM or Ctrl-C: stop the runs (each resumes from its last checkpoint next time)."""


def raise_stop(*_):
    raise Stop()
