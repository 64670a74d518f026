"""The local backend: a pool of train processes on this machine, each pinned to its own cores and
given its share of the visible GPUs."""

from __future__ import annotations

import os
import subprocess
import time

from sipp_pomdp.run.rundir import lock_holder
from sipp_pomdp.run.sweep.display import Display
from sipp_pomdp.run.sweep.grid import Cell, GridError
from sipp_pomdp.run.sweep.planning import ELSEWHERE, to_do
from sipp_pomdp.run.sweep.start import STOP_WAIT, Stop, log_tail, start_train


def local_slots(cores: list[int], cores_per_run: int, gpu_ids: list[str], gpus_per_run: float
                ) -> list[tuple[list[int], str | None]]:
    """The runs that fit at once: each its own ``cores_per_run`` cores and, with ``gpus_per_run``,
    its share of the cards (0.5: two runs per card; 2: two cards per run) as CUDA_VISIBLE_DEVICES."""
    if cores_per_run < 1:
        raise GridError(f"--cores-per-run must be >= 1, got {cores_per_run}")
    slots = len(cores) // cores_per_run
    if slots == 0:
        raise GridError(f"--cores-per-run {cores_per_run} is more than the {len(cores)} cores this process may use")
    cpu_sets = [cores[i * cores_per_run:(i + 1) * cores_per_run] for i in range(slots)]
    if not gpus_per_run:
        return [(c, None) for c in cpu_sets]
    if not gpu_ids:
        raise GridError("--gpus-per-run: no CUDA device is visible here")
    if gpus_per_run <= 1:
        per_card = int(1 / gpus_per_run + 1e-9)
        shares = [gpu for _ in range(per_card) for gpu in gpu_ids]  # round robin: spread over the cards first
    else:
        if gpus_per_run != int(gpus_per_run):
            raise GridError(f"--gpus-per-run above 1 must be a whole number of cards, got {gpus_per_run}")
        n = int(gpus_per_run)
        if n > len(gpu_ids):
            raise GridError(f"--gpus-per-run {n}: only {len(gpu_ids)} CUDA devices are visible")
        shares = [",".join(gpu_ids[i * n:(i + 1) * n]) for i in range(len(gpu_ids) // n)]
    return list(zip(cpu_sets, shares))


def visible_gpus() -> list[str]:
    listed = os.environ.get("CUDA_VISIBLE_DEVICES")
    if listed is not None:
        return [g.strip() for g in listed.split(",") if g.strip() and g.strip() != "-1"]
    import torch  # here: --help and the sweep process itself never load torch otherwise

    return [str(i) for i in range(torch.cuda.device_count())]


def run_local(cells: list[Cell], states: dict[str, str], display: Display, cores_per_run: int,
              gpus_per_run: float) -> None:
    cores = sorted(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else list(range(os.cpu_count() or 1))
    slots = local_slots(cores, cores_per_run, visible_gpus() if gpus_per_run else [], gpus_per_run)
    device = "cuda" if gpus_per_run else "cpu"
    queue = [c for c in cells if to_do(states[c.name])]
    display.event(f"local: {len(queue)} run(s) to do, {min(len(slots), len(queue))} at once "
                  f"({cores_per_run} core(s){f', {gpus_per_run} GPU(s)' if gpus_per_run else ''} each)")
    running: dict[int, tuple[Cell, subprocess.Popen]] = {}
    try:
        while queue or running:
            for slot, (slot_cores, gpus) in enumerate(slots):
                while slot not in running and queue:
                    cell = queue.pop(0)
                    holder = lock_holder(cell.run_dir)  # taken since the plan, by a train in another terminal
                    if holder:
                        states[cell.name] = f"{ELSEWHERE} ({holder})"
                        display.event(f"skip {cell.name}: {states[cell.name]}")
                        continue
                    running[slot] = (cell, start_train(cell, cores_per_run, slot_cores, gpus, device))
                    states[cell.name] = "running"
                    display.event(f"start {cell.name} on cores {','.join(map(str, slot_cores))}"
                                  + (f", GPU {gpus}" if gpus else ""))
            for slot, (cell, proc) in list(running.items()):
                rc = proc.poll()
                if rc is None:
                    continue
                del running[slot]
                states[cell.name] = "done" if rc == 0 else "failed"
                display.event(f"{states[cell.name]} {cell.name}" + ("" if rc == 0 else f" (exit {rc}): {log_tail(cell)}"))
            display.draw()
            time.sleep(0.5)
    except (Stop, KeyboardInterrupt):
        for cell, proc in running.values():
            proc.terminate()  # train checkpoints at its iteration's end on SIGTERM, and resumes from there
            states[cell.name] = "stopped"
        if running:
            display.event(f"stopping: {len(running)} run(s) checkpoint at the end of their iteration "
                          f"(up to {STOP_WAIT:.0f} s; Ctrl-C again to stop at once)")
        deadline = time.monotonic() + STOP_WAIT
        for _, proc in running.values():
            try:
                proc.wait(timeout=max(0.0, deadline - time.monotonic()))
            except subprocess.TimeoutExpired:
                proc.kill()
        raise
