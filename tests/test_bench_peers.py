"""`sipp-pomdp bench peers`: the schedule, the table and CSV, and running without the peer packages."""

import argparse
import csv
import importlib.util
from collections import Counter

import pytest

from sipp_pomdp.bench import peers
from sipp_pomdp.bench.results import write_rows
from sipp_pomdp.cli import bench as bench_cli


def parse(argv):
    parser = argparse.ArgumentParser()
    bench_cli.add_arguments(parser)
    return parser.parse_args(["peers", *argv])


def test_schedule_measures_every_cell_once_per_round_and_rotates_the_order():
    systems = ["goal", "memory_maze_9x9", "miniworld_maze"]
    cells = peers.schedule(systems, sizes=[84, 64], env_counts=[1, 2, 4], rounds=3)
    assert len(cells) == 3 * 2 * 3 * 3
    for r in range(3):
        in_round = Counter((c.size, c.envs, c.system) for c in cells if c.round == r)
        assert set(in_round.values()) == {1} and len(in_round) == 2 * 3 * 3
    # rounds run one after the other: drift between rounds hits every system
    assert [c.round for c in cells] == sorted(c.round for c in cells)
    firsts = [next(c.system for c in cells if c.round == r and (c.size, c.envs) == (84, 1)) for r in range(3)]
    assert firsts == systems  # each system leads a group once in three rounds


def test_systems_resolve_groups_and_reject_unknown_names():
    assert peers.resolve_systems(["ours"]) == list(peers.OURS)
    assert peers.resolve_systems(["goal", "peers", "goal"]) == ["goal", *peers.PEERS]
    assert len(peers.resolve_systems(["all"])) == 8
    with pytest.raises(ValueError, match="unknown system 'maze'.*memory_maze_9x9"):
        peers.resolve_systems(["maze"])
    assert bench_cli.run(parse(["--systems", "maze"])) == 2
    assert bench_cli.run(parse(["--vector", "1"])) == 2


def test_each_system_gets_its_environment_before_it_starts():
    env = peers.system_environ("miniworld_maze", None, base={})
    assert env == {"PYOPENGL_PLATFORM": "egl"}
    assert peers.system_environ("miniworld_maze", None, base={"PYOPENGL_PLATFORM": "osmesa"}) == {
        "PYOPENGL_PLATFORM": "osmesa"}  # what the user set wins
    assert peers.system_environ("memory_maze_9x9", "0", base={})["LP_NUM_THREADS"] == "0"
    assert peers.system_environ("goal", "0", base={}) == {"LP_NUM_THREADS": "0"}


def fake_results():
    # (system, size, envs) -> one dict per round
    return {
        ("goal", 84, 1): [{"rate": 300.0, "raw": 330.0}, {"rate": 400.0, "raw": 420.0}],
        ("goal", 84, 2): [{"rate": 760.0}, {"rate": 700.0}],
        ("memory_maze_9x9", 84, 1): [{"rate": 60.0}, {"rate": 80.0}],
        ("memory_maze_9x9", 84, 2): [{"rate": 150.0}, {"rate": 100.0}],
        ("miniworld_maze", 84, 1): [{"rate": 800.0}, {"rate": 500.0}],
        # miniworld_maze x2 failed: no entry
    }


def test_table_rows_are_best_of_rounds_with_ratios_in_the_same_group(tmp_path):
    systems = ["goal", "memory_maze_9x9", "miniworld_maze"]
    rows = peers.summarize(fake_results(), systems, [84], [1, 2])
    by = {(r["system"], r["envs"]): r for r in rows}
    assert len(rows) == 5
    goal1 = by[("goal", 1)]
    assert goal1["steps_per_s"] == 400.0 and goal1["median_steps_per_s"] == 350.0 and goal1["rounds"] == 2
    assert goal1["raw_mujoco_per_s"] == 420.0 and goal1["ours_over_raw"] == round(400 / 420, 3)
    assert goal1["ours_over_MemoryMaze-9x9"] == 5.0 and goal1["ours_over_MiniWorld-Maze"] == 0.5
    goal2 = by[("goal", 2)]
    assert goal2["scaling_over_1"] == 1.9 and goal2["ours_over_MemoryMaze-9x9"] == round(760 / 150, 2)
    assert goal2["ours_over_MiniWorld-Maze"] == ""  # no peer figure in that group, no ratio
    assert by[("MemoryMaze-9x9", 1)]["ours_over_MemoryMaze-9x9"] == ""  # ratios only on our rows

    text = peers.format_table(rows)
    assert "84x84, 1 process" in text and "84x84, AsyncVectorEnv of 2" in text
    goal_line = next(line for line in text.splitlines() if line.startswith("goal"))
    assert goal_line.split() == ["goal", "400", "350", "420", "0.95", "5.00", "0.50"]

    path = tmp_path / "peers.csv"
    write_rows(rows, path)
    with open(path, newline="") as f:
        back = list(csv.DictReader(f))
    assert [r["system"] for r in back] == [r["system"] for r in rows]
    assert back[0]["ours_over_MemoryMaze-9x9"] == "5.0"
    assert [p.name for p in tmp_path.iterdir()] == ["peers.csv"]  # no temporary left behind


def test_missing_peer_is_skipped_with_the_install_line(monkeypatch, capsys):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec",
                        lambda name, *a: None if name in ("memory_maze", "gym") else real(name, *a))
    assert bench_cli.run(parse(["--systems", "memory_maze_9x9"])) == 2
    out = capsys.readouterr()
    assert "MemoryMaze-9x9: skipped" in out.out and "install the bench extra: pip install 'sipp-pomdp[bench]'" in out.out
    assert "nothing to measure" in out.err


def test_a_short_run_measures_ours_in_its_own_process_and_skips_a_missing_peer(monkeypatch, capsys, tmp_path):
    real = importlib.util.find_spec
    monkeypatch.setattr(importlib.util, "find_spec", lambda name, *a: None if name == "miniworld" else real(name, *a))
    path = tmp_path / "out.csv"
    args = parse(["--systems", "goal", "miniworld_maze", "--sizes", "16", "--vector", "--steps", "20",
                  "--rounds", "1", "--csv", str(path)])
    assert bench_cli.run(args) == 0
    out = capsys.readouterr().out
    assert "MiniWorld-Maze: skipped" in out and "[1/1 round 1" in out and "wrote" in out
    with open(path, newline="") as f:
        (row,) = list(csv.DictReader(f))
    assert row["system"] == "goal" and row["size"] == "16" and row["envs"] == "1"
    assert float(row["steps_per_s"]) > 0 and float(row["raw_mujoco_per_s"]) > 0


def test_a_failing_measurement_reports_its_error():
    with pytest.raises(peers.MeasurementError, match="unknown system 'nope'"):
        peers.run_measurement("nope", 16, 1, 10, 1, None, timeout=120)
