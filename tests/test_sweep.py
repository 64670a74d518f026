"""`sipp-pomdp sweep`: a tiny grid (2 tasks x 2 agents x 1 seed) on the local backend and on a
local Ray, killed and resumed, refused when it changed; grid-file errors with their line."""

import csv
import os
import signal
import socket
import subprocess
import sys
import time
from pathlib import Path

import pytest
import yaml

from sipp_pomdp.cores import usable_cores
from sipp_pomdp.run.config import resolve_config, with_precision
from sipp_pomdp.run.sweep import (RAY_LOOPBACK_ENV, GridError, check_shared_folder, load_grid, local_slots, plan,
                                  sweeps_dir)

TASKS = ["goal", "goal_tunnel"]
AGENTS = ["ppo", "sipp_replay"]
RUNS = [f"{t}-{a}-seed0" for t in TASKS for a in AGENTS]
# 256 live steps in two rows of 64 x 2 envs; 50-step episodes so that the report has numbers
TINY_GRID = """\
tasks: [goal, goal_tunnel]
agents: [ppo, sipp_replay]
seeds: [0]
budget: 256
num_envs: 2
set:
  ppo.n_steps: 64
  ppo.epochs: 1
  train.checkpoint_every: 128
  env.max_steps: 50
out: {out}
"""


def _grid(tmp_path: Path, text: str = TINY_GRID) -> Path:
    path = tmp_path / "grid.yaml"
    path.write_text(text.format(out=tmp_path / "out"))
    return path


def _sweep(*args, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sipp_pomdp", "sweep", *map(str, args), "--refresh", "1"],
                          capture_output=True, text=True, timeout=600, **kwargs)


def _live_steps(run_dir: Path) -> list[int]:
    with open(run_dir / "metrics.csv", newline="") as f:
        return [int(row["live_steps"]) for row in csv.DictReader(f)]


def _wait_for_a_row(sweep: subprocess.Popen, run_dir: Path, timeout: float = 300) -> None:
    """Until the run has written a metrics row (so the sweep's train is under way), the sweep still running."""
    deadline = time.monotonic() + timeout
    while sweep.poll() is None and time.monotonic() < deadline:
        if (run_dir / "metrics.csv").is_file() and _live_steps(run_dir):
            break
        time.sleep(0.1)
    assert sweep.poll() is None, sweep.stderr.read().decode()
    assert (run_dir / "metrics.csv").is_file() and _live_steps(run_dir), f"no metrics row in {timeout:.0f} s"


def _assert_finished(out: Path) -> None:
    for name in RUNS:
        run_dir = out / name
        assert _live_steps(run_dir) == [128, 256], name  # no row lost, none twice
        assert (run_dir / "metrics.csv").read_text().count("live_steps") == 1
        assert (run_dir / "final.pt").is_file()
    report = (out / "report" / "final.md").read_text()
    assert all(f"| {t} " in report for t in TASKS) and all(a in report for a in AGENTS)


def test_local_sweep_runs_the_grid_then_skips_it_and_refuses_a_changed_grid(tmp_path):
    grid = _grid(tmp_path)
    out = tmp_path / "out"
    result = _sweep(grid)
    assert result.returncode == 0, result.stdout + result.stderr
    _assert_finished(out)
    # each cell is the run directory `train` makes for the same arguments
    config = yaml.safe_load((out / "goal_tunnel-sipp_replay-seed0" / "config.yaml").read_text())
    asked = resolve_config("sipp_replay", "arena", "goal_tunnel", 0, 256, 2,
                           ["ppo.n_steps=64", "ppo.epochs=1", "train.checkpoint_every=128", "env.max_steps=50"])
    assert config == with_precision(asked, "cpu")[0]  # a run records the precision train.precision=auto chose
    assert "4/4 runs finished" in result.stdout and (out / "logs" / "goal-ppo-seed0.log").is_file()

    before = {name: (out / name / "metrics.csv").read_text() for name in RUNS}
    again = _sweep(grid)
    assert again.returncode == 0, again.stderr
    assert "0 run(s) to do" in again.stdout
    assert {name: (out / name / "metrics.csv").read_text() for name in RUNS} == before

    grid.write_text(grid.read_text().replace("ppo.epochs: 1", "ppo.epochs: 1\n  ppo.lr: 0.0003"))
    changed = _sweep(grid)
    assert changed.returncode == 2
    assert "4 run directories" in changed.stderr and "agent.ppo.lr: 0.0001 -> 0.0003" in changed.stderr
    assert str(out / "goal-ppo-seed0") in changed.stderr and "--out" in changed.stderr
    assert {name: (out / name / "metrics.csv").read_text() for name in RUNS} == before


def test_a_sweep_killed_halfway_finishes_when_run_again(tmp_path):
    """SIGKILL of the sweep alone (as a lost SSH connection's hang-up does not always reach the
    trains): every train it started stops within 30 s (PR_SET_PDEATHSIG's SIGTERM, after its iteration's
    checkpoint), and a re-run resumes."""
    psutil = pytest.importorskip("psutil")
    grid = _grid(tmp_path)
    out = tmp_path / "out"
    proc = subprocess.Popen([sys.executable, "-m", "sipp_pomdp", "sweep", str(grid), "--no-report"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, start_new_session=True)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and proc.poll() is None:
            if any((out / n / "metrics.csv").is_file() and _live_steps(out / n) for n in RUNS):
                break
            time.sleep(0.1)
        assert proc.poll() is None, proc.stderr.read().decode()
        started = psutil.Process(proc.pid).children(recursive=True)
        # one a core: both runs on two cores, one at a time where the tests were given a single core
        expected = min(len(RUNS), usable_cores())
        assert sum("sipp_pomdp train" in " ".join(p.cmdline()) for p in started) == expected
        os.kill(proc.pid, signal.SIGKILL)  # the sweep only
        proc.wait()
        gone, alive = psutil.wait_procs(started, timeout=30)
        assert not alive, [(p.pid, p.name()) for p in alive]
    finally:
        try:
            os.killpg(proc.pid, signal.SIGKILL)  # whatever is left of its group
        except ProcessLookupError:
            pass
        proc.wait()
    assert not all((out / n / "final.pt").is_file() for n in RUNS)
    states = plan(load_grid(grid))
    assert "resume" in states.values()  # the run that had written a row
    result = _sweep(grid)
    assert result.returncode == 0, result.stdout + result.stderr
    _assert_finished(out)


def _kill_the_ray_worker_of_a_run_once_it_logs(out: Path, killed: list, sweep_over) -> None:
    """SIGKILL the Ray worker (the parent of a `train` process) once that run has a metrics row;
    it watches until the sweep is over, not for a fixed time: on a loaded machine Ray's workers
    took over 5 minutes to log their first row."""
    while not sweep_over.is_set():
        for name in RUNS:
            if not ((out / name / "metrics.csv").is_file() and _live_steps(out / name)):
                continue
            for pid in filter(str.isdigit, os.listdir("/proc")):
                try:
                    cmdline = Path(f"/proc/{pid}/cmdline").read_bytes().split(b"\0")
                    parent = int(Path(f"/proc/{pid}/stat").read_text().rsplit(")", 1)[1].split()[1])
                    parent_cmd = Path(f"/proc/{parent}/cmdline").read_bytes()
                except (OSError, ValueError, IndexError):
                    continue
                if b"train" in cmdline and str(out / name).encode() in cmdline and b"ray" in parent_cmd:
                    os.kill(parent, signal.SIGKILL)
                    killed.append(name)
                    return
        time.sleep(0.1)


def test_ray_sweep_runs_the_grid_on_a_local_ray_and_retries_a_dead_worker(tmp_path):
    ray = pytest.importorskip("ray", reason="Ray is not installed (pip install 'sipp-pomdp[ray]')")
    import threading

    from sipp_pomdp.cli import main

    grid = _grid(tmp_path)
    out = tmp_path / "out"
    killed: list[str] = []
    sweep_over = threading.Event()
    killer = threading.Thread(target=_kill_the_ray_worker_of_a_run_once_it_logs, args=(out, killed, sweep_over),
                              daemon=True)
    ray.init(num_cpus=2, include_dashboard=False, object_store_memory=10**8, log_to_driver=False)
    try:
        killer.start()
        assert main(["sweep", str(grid), "--backend", "ray", "--refresh", "1"]) == 0
    finally:
        sweep_over.set()
        ray.shutdown()
    killer.join(timeout=5)
    _assert_finished(out)
    assert (out / ".sweep").is_file()
    # the run whose worker died was retried by Ray and resumed from its checkpoint
    assert len(killed) == 1
    log = (out / "logs" / f"{killed[0]}.log").read_text()
    assert log.count("$ sipp-pomdp train") == 2 and "$ sipp-pomdp train --resume" in log


ONE_RUN_GRID = """\
tasks: [goal]
agents: [ppo]
seeds: [0]
budget: 1280
num_envs: 2
set:
  ppo.n_steps: 64
  ppo.epochs: 1
  train.checkpoint_every: 128
out: {out}
"""


def _is_loopback(ip: str) -> bool:
    import ipaddress

    address = ipaddress.ip_address(ip)
    return address.is_loopback or (address.version == 6 and address.ipv4_mapped is not None
                                   and address.ipv4_mapped.is_loopback)


# Ray's two agents wait out a hard-coded 60 s timeout of their last report to the dead GCS
# (ray/_private/process_watcher.py, publish_error_to_driver) before they exit; they train nothing.
RAY_AGENTS = ("ray::DashboardAgent", "ray::RuntimeEnvAgent")


def test_a_ray_the_sweep_starts_listens_on_loopback_and_goes_with_its_killed_driver(tmp_path):
    """Issue 25: every socket a Ray that the sweep starts itself listens on is on loopback; when
    the driver is killed with SIGKILL, its train (after its iteration's checkpoint), the train's env
    workers and Ray's own processes exit within 30 s (Ray's two agents within 70 s); the sweep run
    again resumes the run with no row lost or twice."""
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'sipp-pomdp[ray]')")
    psutil = pytest.importorskip("psutil")
    grid = _grid(tmp_path, ONE_RUN_GRID)
    run_dir = tmp_path / "out" / "goal-ppo-seed0"
    env = {k: v for k, v in os.environ.items() if k not in ("RAY_ADDRESS", RAY_LOOPBACK_ENV)}
    sweep = [sys.executable, "-m", "sipp_pomdp", "sweep", str(grid), "--backend", "ray", "--cores-per-run", "2",
             "--no-report", "--refresh", "1"]
    proc = subprocess.Popen(sweep, stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, start_new_session=True)
    started = []
    try:
        _wait_for_a_row(proc, run_dir)
        started = psutil.Process(proc.pid).children(recursive=True)
        names = " ".join(" ".join(p.cmdline()) for p in started)
        assert "gcs_server" in names and "raylet" in names and "sipp_pomdp train" in names, names
        # the train waits while the sockets are listed and its driver killed: on a quiet machine it
        # finished its budget during the listing once, and a finished run tests no kill (10 rows of room too)
        trains = [p for p in started if "sipp_pomdp train" in " ".join(p.cmdline())]
        for p in trains:
            p.suspend()
        listening = [(p.name(), c.laddr.ip, c.laddr.port) for p in [psutil.Process(proc.pid), *started]
                     for c in p.net_connections(kind="inet")
                     if c.status == psutil.CONN_LISTEN or (c.type == socket.SOCK_DGRAM and c.laddr)]
        assert listening and all(_is_loopback(ip) for _, ip, _ in listening), listening
        agents = [p for p in started if p.name() in RAY_AGENTS]
        os.kill(proc.pid, signal.SIGKILL)  # the driver alone: no terminal's hang-up, no group kill
        proc.wait()
        killed = time.monotonic()
        for p in trains:  # it may now see its parent's death signal (SIGTERM waits while stopped)
            p.resume()
        gone, alive = psutil.wait_procs([p for p in started if p not in agents], timeout=30)
        assert not alive, [(p.pid, p.name()) for p in alive]
        assert not (run_dir / "final.pt").exists()
        # run again (on the local backend: the resume is the same, without a second Ray's start)
        again = subprocess.run([*sweep[:5], "--backend", "local", *sweep[7:]], capture_output=True, text=True,
                               timeout=600, env=env)
        assert again.returncode == 0, again.stdout + again.stderr
        gone, alive = psutil.wait_procs(agents, timeout=max(0.0, killed + 70 - time.monotonic()))
        assert not alive, [(p.pid, p.name()) for p in alive]
    finally:
        if proc.poll() is None:
            proc.kill()
        for p in started:
            try:
                p.kill()
            except psutil.Error:
                pass
    assert _live_steps(run_dir) == list(range(128, 1281, 128))  # resumed: no row lost, none twice
    assert (run_dir / "metrics.csv").read_text().count("live_steps") == 1
    assert "$ sipp-pomdp train --resume" in (tmp_path / "out" / "logs" / "goal-ppo-seed0.log").read_text()


HEAD = """
import os, sys, time
os.environ["RAY_ENABLE_WINDOWS_OR_OSX_CLUSTER"] = "0"  # on loopback, as the sweep's own Ray
import ray
ray.init(address="local", num_cpus=2, include_dashboard=False, log_to_driver=False)
print(ray.get_runtime_context().gcs_address, flush=True)
time.sleep(600)
"""


def test_a_cluster_stops_the_train_of_a_sweep_whose_driver_was_killed(tmp_path):
    """Issue 25: on a cluster (--address), the sweep killed with SIGKILL leaves a task without its
    driver; Ray stops the task's worker, and its train (PR_SET_PDEATHSIG) and env workers go with
    it, within 30 s (after the iteration's checkpoint), while the cluster itself lives on."""
    pytest.importorskip("ray", reason="Ray is not installed (pip install 'sipp-pomdp[ray]')")
    psutil = pytest.importorskip("psutil")
    grid = _grid(tmp_path, ONE_RUN_GRID)
    run_dir = tmp_path / "out" / "goal-ppo-seed0"
    env = {**{k: v for k, v in os.environ.items() if k != "RAY_ADDRESS"}, RAY_LOOPBACK_ENV: "0"}
    head = subprocess.Popen([sys.executable, "-c", HEAD], stdout=subprocess.PIPE, text=True, env=env,
                            start_new_session=True)
    cluster, sweep = [], None
    try:
        address = head.stdout.readline().strip()
        assert address, "the test's Ray head did not start"
        sweep = subprocess.Popen([sys.executable, "-m", "sipp_pomdp", "sweep", str(grid), "--backend", "ray",
                                  "--address", address, "--cores-per-run", "2", "--no-report", "--refresh", "1"],
                                 stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, env=env, start_new_session=True)
        _wait_for_a_row(sweep, run_dir)
        cluster = psutil.Process(head.pid).children(recursive=True)
        trains = [p for p in cluster if "sipp_pomdp train" in " ".join(p.cmdline())]
        assert len(trains) == 1, [" ".join(p.cmdline()) for p in cluster]
        task = [trains[0].parent(), trains[0], *trains[0].children(recursive=True)]  # Ray's worker, train, env workers
        os.kill(sweep.pid, signal.SIGKILL)
        sweep.wait()
        gone, alive = psutil.wait_procs(task, timeout=30)
        assert not alive, [(p.pid, p.name()) for p in alive]
        assert head.poll() is None and any(p.is_running() and p.name() == "raylet" for p in cluster)
    finally:
        for proc in (sweep, head):
            if proc is not None and proc.poll() is None:
                proc.kill()
                proc.wait()
        for p in cluster:
            try:
                p.kill()
            except psutil.Error:
                pass
    assert _live_steps(run_dir) and not (run_dir / "final.pt").exists()


def test_a_ray_worker_that_cannot_see_the_sweep_folder_fails_clearly(tmp_path):
    (tmp_path / ".sweep").write_text("the driver's token\n")
    check_shared_folder(tmp_path, "the driver's token")
    with pytest.raises(GridError, match="not the sweep's folder.*every node can reach"):
        check_shared_folder(tmp_path, "another token")  # a same-named local folder, not the shared one
    with pytest.raises(GridError, match="cannot read .*every node can reach"):
        check_shared_folder(tmp_path / "missing", "the driver's token")


BAD_GRIDS = [
    ("tasks:\n  - goal\n  - goal_nowhere\nagents: [ppo]\nseeds: [0]\nout: o\n", 3, "tasks", "unknown task"),
    ("tasks: [goal]\nagents:\n  - ppo\n  - sipp_nope\nseeds: [0]\nout: o\n", 4, "agents", "no agent preset"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: [0]\nset:\n  ppo.n_steps: 64\n  ppo.nope: 1\nout: o\n", 6,
     "set.ppo.nope", "unknown key"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: [0]\nset:\n  ppo.lr:\n    - 0.0001\n    - fast\nout: o\n", 7,
     "set.ppo.lr", "expected a value like"),
    ("atari:\n  - Gravitar\n  - Gravitr\nagents: [atari_rnd]\nseeds: [0]\nout: o\n", 3, "atari",
     "unknown Atari game"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: []\nout: o\n", 3, "seeds", "zero seeds"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: 0\nout: o\n", 3, "seeds", "zero seeds"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: [0]\nbudget: -5\nout: o\n", 4, "budget", "positive"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: [0]\nbudget:\n  goal: 100\n  goal_tunnel: 200\nout: o\n", 6,
     "budget.goal_tunnel", "not a task of this grid"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: [0]\nsteps: 100\nout: o\n", 4, "steps", "unknown key"),
    ("tasks: [goal]\nagents: [ppo]\nseeds: [0]\nnum_envs: 1\nset:\n  ppo.n_steps: 2\n  ppo.minibatches: 7\n"
     "out: o\n", 5, "set", "minibatches=7 exceeds"),
]


@pytest.mark.parametrize("text, line, field, message", BAD_GRIDS)
def test_a_bad_grid_names_its_line_and_field(tmp_path, text, line, field, message):
    grid = tmp_path / "grid.yaml"
    grid.write_text(text)
    with pytest.raises(GridError) as err:
        load_grid(grid)
    assert str(err.value).startswith(f"{grid}:{line}: {field}: "), str(err.value)
    assert message in str(err.value)


def test_a_bad_grid_starts_nothing(tmp_path):
    grid = tmp_path / "grid.yaml"
    grid.write_text(f"tasks: [goal]\nagents: [ppo]\nseeds: [0]\nset:\n  ppo.nope: 1\nout: {tmp_path / 'out'}\n")
    result = _sweep(grid)
    assert result.returncode == 2
    assert result.stderr.startswith(f"sipp-pomdp sweep: error: {grid}:5: set.ppo.nope: --set 'ppo.nope=1': unknown key")
    assert len(result.stderr.strip().splitlines()) == 1
    assert "Traceback" not in result.stderr and not (tmp_path / "out").exists()


def test_set_lists_expand_as_a_product_with_named_run_directories(tmp_path):
    grid = tmp_path / "grid.yaml"
    grid.write_text("tasks: [goal]\nagents: [ppo]\nseeds: 2\nset:\n  ppo.lr: [1.0e-4, 3e-4]\n  ppo.epochs: 2\n"
                    "out: o\n")
    cells = load_grid(grid)
    # seeds vary slowest, so that a grid stopped part-way has compared every cell on its first seeds
    assert [c.name for c in cells] == ["goal-ppo-ppo.lr=0.0001-seed0", "goal-ppo-ppo.lr=3e-4-seed0",
                                       "goal-ppo-ppo.lr=0.0001-seed1", "goal-ppo-ppo.lr=3e-4-seed1"]
    assert [c.config["agent"]["ppo"]["lr"] for c in cells] == [1e-4, 3e-4, 1e-4, 3e-4]
    assert all(c.config["agent"]["ppo"]["epochs"] == 2 and c.run_dir.parent == Path("o").resolve() for c in cells)


def test_a_grid_starts_task_by_task_and_seed_by_seed():
    """So a long grid stopped part-way has whole tasks, each with every agent on the same seeds."""
    cells = load_grid(sweeps_dir() / "hard_tasks.yaml")
    assert [(c.env_name, c.agent, c.seed) for c in cells[:4]] == [
        ("goal_on_wall", "ppo", 0), ("goal_on_wall", "sipp_replay", 0), ("goal_on_wall", "sil_ppo", 0),
        ("goal_on_wall", "ppo", 1)]
    assert [c.env_name for c in cells] == ["goal_on_wall"] * 9 + ["goal_occluded_tunnel"] * 9
    assert {c.config["total_steps"] for c in cells} == {1_000_000}
    assert {c.config["train"]["checkpoint_every"] for c in cells} == {20_000}


def test_shipped_grids_are_the_papers_experiments():
    arenas = load_grid(sweeps_dir() / "paper_arenas.yaml")
    assert len(arenas) == 5 * 2 * 5
    budgets = {(c.config["env"]["name"], c.config["agent"]["name"]): c.config["total_steps"] for c in arenas}
    # the x-axes of the paper's Figure 9
    assert budgets == {(task, agent): steps for task, steps in [
        ("goal", 300_000), ("goal_behind_wall", 1_000_000), ("goal_tunnel", 1_000_000),
        ("goal_occluded_tunnel", 2_000_000), ("goal_on_wall", 1_000_000)] for agent in ("ppo", "sipp_replay")}
    assert {c.config["agent"]["name"] for c in arenas} == {"ppo", "sipp_replay"}
    atari = load_grid(sweeps_dir() / "paper_atari.yaml")
    assert {c.env_name for c in atari} == {"Gravitar", "Venture", "Solaris"}
    assert {c.config["agent"]["name"] for c in atari} == {"atari_rnd", "atari_rnd_sipp"}
    assert {c.config["total_steps"] for c in atari} == {500_000_000}


def test_local_slots_pin_cores_and_share_gpus():
    assert local_slots([0, 1, 2, 3, 4], 2, [], 0) == [([0, 1], None), ([2, 3], None)]
    assert local_slots([0, 1, 2, 3], 1, ["0", "1"], 0.5) == [([0], "0"), ([1], "1"), ([2], "0"), ([3], "1")]
    assert local_slots(list(range(8)), 2, ["0", "1", "2", "3"], 2) == [([0, 1], "0,1"), ([2, 3], "2,3")]
    with pytest.raises(GridError, match="more than the 2 cores"):
        local_slots([0, 1], 4, [], 0)
    with pytest.raises(GridError, match="no CUDA device"):
        local_slots([0, 1], 1, [], 1)


def test_torch_threads_follow_omp_num_threads_where_lower(monkeypatch):
    from sipp_pomdp.cores import auto_threads

    monkeypatch.delenv("OMP_NUM_THREADS", raising=False)
    cores = auto_threads()
    monkeypatch.setenv("OMP_NUM_THREADS", "1")
    assert auto_threads() == 1
    monkeypatch.setenv("OMP_NUM_THREADS", "999")
    assert auto_threads() == cores


def test_every_grid_that_compares_agents_trains_them_in_one_precision():
    """Issue 49: train.precision auto gave bf16 on one CPU kind and fp32 on the others within one grid."""
    from sipp_pomdp.run.sweep.grid import sweeps_dir

    for path in sorted(sweeps_dir().glob("*.yaml")):
        cells = load_grid(path)
        if len({c.agent for c in cells}) < 2:
            continue
        precisions = {c.config["train"]["precision"] for c in cells}
        assert precisions == {"fp32"}, f"{path.name}: {precisions}"
