"""One writer per run directory (issue 25): train holds RUN/.lock for its whole life; a second
train on the directory is refused in one line with exit 1 before it writes anything; sweep skips
a run that another process trains; a holder killed with SIGKILL leaves nothing stale."""

import csv
import io
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.run.rundir import RunLocked, lock_holder, lock_run_dir
from sipp_pomdp.run.sweep import Display, load_grid, plan, run_local

TINY_SETS = ["ppo.n_steps=64", "ppo.epochs=1", "train.checkpoint_every=128"]


def _rows(run_dir: Path) -> list[int]:
    with open(run_dir / "metrics.csv", newline="") as f:
        return [int(row["live_steps"]) for row in csv.DictReader(f)]


def test_a_second_train_on_a_run_in_training_exits_1_in_one_line_and_the_first_writes_every_row_once(tmp_path):
    run_dir = tmp_path / "run"
    config = resolve_config("ppo", "arena", "goal", 0, total_steps=100_000, num_envs=2, sets=TINY_SETS)
    run_dir.mkdir()
    (run_dir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))  # a run killed before its first checkpoint
    train = [sys.executable, "-m", "sipp_pomdp", "train", "--resume", str(run_dir), "--no-progress", "--env-workers", "0"]
    first = subprocess.Popen(train, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE)
    try:
        deadline = time.monotonic() + 300
        while first.poll() is None and time.monotonic() < deadline and not (run_dir / ".lock").is_file():
            time.sleep(0.1)  # on the old code, whatever the first had written by when the second started
        config_before = (run_dir / "config.yaml").read_text()
        # a resume that would write at once (its new budget into config.yaml) and then append rows
        second = subprocess.Popen([*train[:-2], "--steps", "200000"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
                                  text=True)
        try:
            out, err = second.communicate(timeout=120)
        finally:
            if second.poll() is None:
                second.kill()
                second.wait()
        assert second.returncode == 1, err
        assert len(err.strip().splitlines()) == 1 and not out, err
        assert str(run_dir) in err and f"PID {first.pid}" in err, err
        assert (run_dir / "config.yaml").read_text() == config_before
        while first.poll() is None and time.monotonic() < deadline and not (
                (run_dir / "metrics.csv").is_file() and _rows(run_dir)):
            time.sleep(0.2)
        assert first.poll() is None, first.stderr.read().decode()  # untouched, still training
    finally:
        first.send_signal(signal.SIGTERM)  # it unwinds; its rows so far are the run's
        first.wait(timeout=60)
    rows = _rows(run_dir)
    assert rows and rows == list(range(128, 128 * (len(rows) + 1), 128)), rows  # none lost, none twice
    assert (run_dir / "metrics.csv").read_text().count("live_steps") == 1
    assert lock_holder(run_dir) is None


def test_the_lock_names_its_holder_and_goes_with_it_even_after_kill_9(tmp_path):
    run_dir = tmp_path / "run"
    held = lock_run_dir(run_dir)
    assert lock_holder(run_dir) == f"PID {os.getpid()}"
    with pytest.raises(RunLocked, match=rf"{run_dir} is being trained by another process \(PID {os.getpid()}\)"):
        lock_run_dir(run_dir)  # another open of the file, as another process would: refused
    held.close()
    assert lock_holder(run_dir) is None
    holder = subprocess.Popen([sys.executable, "-c", "import sys, time\nfrom sipp_pomdp.run.rundir import lock_run_dir\n"
                               "lock = lock_run_dir(sys.argv[1])\nprint('locked', flush=True)\ntime.sleep(120)",
                               str(run_dir)], stdout=subprocess.PIPE, text=True)
    try:
        assert holder.stdout.readline().strip() == "locked"
        assert lock_holder(run_dir) == f"PID {holder.pid}"
    finally:
        holder.kill()
        holder.wait()
    assert lock_holder(run_dir) is None  # the kernel dropped it: nothing stale
    lock_run_dir(run_dir).close()


GRID = """\
tasks: [goal]
agents: [ppo]
seeds: [0]
budget: 256
num_envs: 2
set:
  ppo.n_steps: 64
  ppo.epochs: 1
out: {out}
"""


def test_sweep_skips_a_run_that_another_process_trains(tmp_path):
    grid = tmp_path / "grid.yaml"
    grid.write_text(GRID.format(out=tmp_path / "out"))
    cells = load_grid(grid)
    cell = cells[0]
    cell.run_dir.mkdir(parents=True)
    (cell.run_dir / "config.yaml").write_text(yaml.safe_dump(cell.config, sort_keys=False))
    elsewhere = f"running elsewhere (PID {os.getpid()})"
    held = lock_run_dir(cell.run_dir)  # as a train in another terminal holds it
    try:
        assert plan(cells) == {cell.name: elsewhere}
        result = subprocess.run([sys.executable, "-m", "sipp_pomdp", "sweep", str(grid), "--no-report"],
                                capture_output=True, text=True, timeout=300)
        assert result.returncode == 1, result.stdout + result.stderr
        assert elsewhere in result.stdout and "0 run(s) to do" in result.stdout
        assert "running elsewhere" in result.stderr and cell.name in result.stderr
        assert not (cell.run_dir.parent / "logs" / f"{cell.name}.log").exists()  # never started
        # the local backend looks again just before it starts a run: the lock may come after the plan
        states = {cell.name: "resume"}
        stream = io.StringIO()
        run_local(cells, states, Display(cells, states, refresh=1.0, stream=stream), cores_per_run=1, gpus_per_run=0)
        assert states == {cell.name: elsewhere} and f"skip {cell.name}: {elsewhere}" in stream.getvalue()
    finally:
        held.close()
    assert not (cell.run_dir / "metrics.csv").exists()
