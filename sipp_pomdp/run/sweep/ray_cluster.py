"""The Ray backend: one Ray task per run, on a cluster or a Ray of the sweep's own, retried after a
worker dies (the run resumes from its checkpoint); the run directories must be on a shared path."""

from __future__ import annotations

import os
import socket
import sys
import time
import uuid
from pathlib import Path

from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.rundir import lock_holder
from sipp_pomdp.run.sweep.display import Display
from sipp_pomdp.run.sweep.grid import Cell, GridError
from sipp_pomdp.run.sweep.planning import RunningElsewhere, read_progress, to_do
from sipp_pomdp.run.sweep.start import STOP_WAIT, Stop, log_tail, start_train

TOKEN_FILE = ".sweep"  # in OUT: a random token that every Ray worker must read back (a shared path)
UNLOCK_WAIT = STOP_WAIT + 10.0  # seconds a Ray task waits for a run's lock: a retried task's old train may
# still be finishing its iteration and checkpoint


def check_shared_folder(out: Path, token: str) -> None:
    """On a Ray worker: the sweep folder must be the driver's (a path every node reaches) and writable."""
    host = socket.gethostname()
    hint = ("run directories must be on a path every node can reach, such as a shared filesystem "
            "mounted at the same path on every node")
    try:
        seen = (out / TOKEN_FILE).read_text().strip()
    except OSError:
        raise GridError(f"node {host}: cannot read {out / TOKEN_FILE}, which the sweep wrote: {hint}") from None
    if seen != token:
        raise GridError(f"node {host}: {out} is not the sweep's folder (a different {TOKEN_FILE} there): {hint}")
    probe = out / f".write-check-{host}-{os.getpid()}"
    try:
        probe.write_text("ok")
        probe.unlink()
    except OSError as exc:
        raise GridError(f"node {host}: cannot write to {out} ({exc.strerror}): {hint}") from None


def ray_train(cell: Cell, cpus: int, device: str, token: str) -> str:
    """A Ray task: one run, resumed if its run directory has begun (so a retry after a worker died
    continues from the run's last checkpoint). Ray sets CUDA_VISIBLE_DEVICES for the GPUs it gave."""
    check_shared_folder(cell.run_dir.parent, token)
    deadline = time.monotonic() + UNLOCK_WAIT
    while (holder := lock_holder(cell.run_dir)) and time.monotonic() < deadline:
        time.sleep(0.5)  # a retry: the dead worker's train unwinds (SIGTERM) and lets go of the lock
    if holder:
        raise RunningElsewhere(holder)
    proc = start_train(cell, cpus, None, None, device)
    try:
        rc = proc.wait()
    finally:
        if proc.poll() is None:
            proc.terminate()
            proc.wait()
    if rc != 0:
        raise GridError(f"{cell.name} on {socket.gethostname()}: train exited {rc}: {log_tail(cell)}")
    return socket.gethostname()


# Ray (2.61) binds its servers to every interface unless its node address is 127.0.0.1, and ray.init
# turns a node address of 127.0.0.1 into this machine's network address, except in the single-machine
# mode it runs on macOS and Windows, which this variable (read when ray is imported) selects on Linux.
RAY_LOOPBACK_ENV = "RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"


def run_ray(cells: list[Cell], states: dict[str, str], display: Display, out: Path, address: str | None,
            cores_per_run: int, gpus_per_run: float, retries: int) -> None:
    own = address is None and not os.environ.get("RAY_ADDRESS")  # no cluster named: a Ray of the sweep's own
    if own and "ray" not in sys.modules:
        os.environ.setdefault(RAY_LOOPBACK_ENV, "0")  # before ray is imported, which reads it
    try:
        import ray  # here: Ray is optional (the ray extra)
    except ImportError:
        raise GridError("--backend ray needs Ray: pip install 'sipp-pomdp[ray]'") from None
    if not ray.is_initialized():
        try:
            # "local": a new Ray on this machine, never one found running here
            ray.init(address="local" if own else address, include_dashboard=False, log_to_driver=False)
        except (ConnectionError, ValueError, RuntimeError) as exc:
            raise GridError(f"cannot start or reach Ray{f' at {address}' if address else ''}: {exc}") from None
        if own and ray.util.get_node_ip_address() != "127.0.0.1":
            display.event(f"warning: this sweep's Ray listens on every interface ({RAY_LOOPBACK_ENV} is "
                          f"{os.environ.get(RAY_LOOPBACK_ENV)!r}, or ray was imported before the sweep set it)")
    token = uuid.uuid4().hex
    atomic_write(out / TOKEN_FILE, token + "\n")
    remote = ray.remote(num_cpus=cores_per_run, num_gpus=gpus_per_run, max_retries=retries)(ray_train)
    device = "cuda" if gpus_per_run else "cpu"
    todo = [c for c in cells if to_do(states[c.name])]
    pending = {}
    for cell in todo:
        pending[remote.remote(cell, cores_per_run, device, token)] = cell
        states[cell.name] = "submitted"
    display.event(f"ray: {len(todo)} run(s) submitted ({cores_per_run} CPU(s)"
                  f"{f', {gpus_per_run} GPU(s)' if gpus_per_run else ''} each, {retries} retries)")
    try:
        while pending:
            done, _ = ray.wait(list(pending), num_returns=1, timeout=min(display.refresh, 5.0))
            for ref in done:
                cell = pending.pop(ref)
                try:
                    host = ray.get(ref)
                    states[cell.name] = "done"
                    display.event(f"done {cell.name} on {host}")
                except Exception as exc:  # the task's own error, or Ray's after the retries ran out
                    cause = getattr(exc, "cause", None)
                    states[cell.name] = str(cause) if isinstance(cause, RunningElsewhere) else "failed"
                    display.event(f"{'skip' if isinstance(cause, RunningElsewhere) else 'failed'} {cell.name}: "
                                  f"{cause if isinstance(cause, GridError) else exc}")
            for cell in pending.values():
                if read_progress(cell.run_dir, cell.metric)["live_steps"] is not None:
                    states[cell.name] = "running"
            display.draw()
    except (Stop, KeyboardInterrupt):
        for ref, cell in pending.items():
            ray.cancel(ref, force=True)
            states[cell.name] = "stopped"
        raise
