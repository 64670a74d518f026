"""`sipp-pomdp sweep GRID.yaml`: a grid of runs, on this machine or a Ray cluster.

A grid file names what to train on (``tasks``, ``arenas`` or ``atari`` games),
``agents`` (presets), ``seeds``, optional ``set`` overrides (a list of values
expands as a product), a ``budget`` of live steps (one number, or one per
task) and ``num_envs``, and the ``out`` folder. Each cell of the grid is an
ordinary run directory that `sipp-pomdp train` makes (``OUT/TASK-AGENT-seedN``,
with ``KEY=VALUE`` parts for the overrides that vary), so `train --resume`,
`evaluate`, `record` and `report` work on it unchanged; each run's output goes
to ``OUT/logs/RUN.log``.

The whole grid is checked before anything starts: every cell's config is
resolved as `train` resolves it, and a run directory already in OUT must
hold the same config (so re-running the command skips finished runs and
resumes the others from their last checkpoint, and a changed grid is refused).

The modules: ``grid`` (the grid file -> cells), ``planning`` (the plan and
resume rules: what is in OUT), ``display`` (the live progress table), ``start`` (one cell's
train process), ``local`` and ``ray_cluster`` (the two backends) and ``reports`` (the report at
the end); this package re-exports their public names.
"""

from sipp_pomdp.run.sweep.display import Display, duration, progress_table
from sipp_pomdp.run.sweep.grid import Cell, ENV_KEYS, GRID_KEYS, GridError, find_grid, load_grid, shipped_grids, sweeps_dir
from sipp_pomdp.run.sweep.local import local_slots, run_local, visible_gpus
from sipp_pomdp.run.sweep.planning import (ELSEWHERE, RunningElsewhere, last_live_steps, plan, read_progress,
                                           to_do)
from sipp_pomdp.run.sweep.ray_cluster import (RAY_LOOPBACK_ENV, TOKEN_FILE, UNLOCK_WAIT, check_shared_folder,
                                              ray_train, run_ray)
from sipp_pomdp.run.sweep.reports import write_reports
from sipp_pomdp.run.sweep.start import Stop, log_tail, raise_stop, start_train

__all__ = [
    "Cell", "Display", "ELSEWHERE", "ENV_KEYS", "GRID_KEYS", "GridError", "RAY_LOOPBACK_ENV", "RunningElsewhere",
    "Stop", "TOKEN_FILE", "UNLOCK_WAIT", "check_shared_folder", "duration", "find_grid", "last_live_steps",
    "load_grid", "local_slots", "log_tail", "plan", "progress_table", "raise_stop", "ray_train", "read_progress",
    "run_local", "run_ray", "shipped_grids", "start_train", "sweeps_dir", "to_do", "visible_gpus", "write_reports",
]
