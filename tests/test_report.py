"""`sipp-pomdp report` on synthetic run directories whose metrics are known."""

import csv
import math
from pathlib import Path

import numpy as np
import pytest
import yaml

from sipp_pomdp.run import report
from sipp_pomdp.run.config import resolve_config


def main(argv):
    """Run `sipp-pomdp report ...` through the command's own parser (as the CLI does)."""
    import argparse

    from sipp_pomdp.cli import report as report_cli

    assert argv[0] == "report"
    parser = argparse.ArgumentParser(prog="sipp-pomdp report")
    report_cli.add_arguments(parser)
    return report_cli.run(parser.parse_args(argv[1:]))


def make_run(root: Path, name: str, task: str, agent: str, seed: int, steps, values,
             kind: str = "arena", episodes=None) -> Path:
    """A run directory as train writes it: config.yaml + metrics.csv."""
    run = root / name
    run.mkdir(parents=True)
    config = {"env": {"kind": kind, "name": task}, "agent": {"name": agent}, "seed": seed,
              "total_steps": int(steps[-1]), "num_envs": 8}
    (run / "config.yaml").write_text(yaml.safe_dump(config))
    metric = "success_rate" if kind == "arena" else "episode_return"
    with open(run / "metrics.csv", "w", newline="") as f:
        w = csv.writer(f)
        # As train writes it: episodes is cumulative, new_episodes finished in the interval.
        w.writerow(["live_steps", "episodes", "new_episodes", "success_rate", "episode_return", "sps", "policy_loss"])
        total = 0
        for i, (s, v) in enumerate(zip(steps, values)):
            n = 1 if episodes is None else episodes[i]
            total += n
            success = "" if kind == "atari" else v
            w.writerow([s, total, n, success, v, 500.0, 0.01])
    return run


def read_csv(path: Path) -> list[dict]:
    with open(path, newline="") as f:
        return list(csv.DictReader(f))


def test_report_tables_hold_known_means_and_spreads(tmp_path):
    steps = np.arange(1, 11) * 1000
    # Each seed's success rate ramps up and then holds a known plateau for the last rows;
    # the last 10% of 10,000 live steps covers the rows at 9,000 and 10,000.
    plateaus = {"sipp": [0.6, 0.8, 1.0], "ppo": [0.2, 0.2, 0.5]}
    for agent, finals in plateaus.items():
        for seed, final in enumerate(finals):
            values = list(np.linspace(0, final, 8)) + [final, final]
            make_run(tmp_path / "runs", f"goal_{agent}_{seed}", "goal", agent, seed, steps, values)
    make_run(tmp_path / "runs", "tunnel_sipp_0", "goal_tunnel", "sipp", 0, steps, [0.5] * 10)

    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0

    for name in ("curves.png", "curves.svg", "final.md", "final.csv", "runs.csv"):
        assert (out / name).stat().st_size > 0, name
    assert (out / "curves.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "<svg" in (out / "curves.svg").read_text()[:2000]

    rows = {(r["task"], r["agent"]): r for r in read_csv(out / "final.csv")}
    assert set(rows) == {("goal", "sipp"), ("goal", "ppo"), ("goal_tunnel", "sipp")}
    for agent, finals in plateaus.items():
        row = rows[("goal", agent)]
        assert int(row["seeds"]) == 3
        assert float(row["mean"]) == pytest.approx(np.mean(finals))
        assert float(row["std"]) == pytest.approx(np.std(finals, ddof=1))
        # IQM of three values is their mean (trim 25% of 3 cuts none); the CI brackets it.
        assert float(row["iqm"]) == pytest.approx(np.mean(finals))
        assert float(row["iqm_ci_low"]) <= float(row["iqm"]) <= float(row["iqm_ci_high"])
        assert float(row["iqm_ci_low"]) >= min(finals) and float(row["iqm_ci_high"]) <= max(finals)
        assert row["live_steps_per_run"] == "10000;10000;10000"
    one_seed = rows[("goal_tunnel", "sipp")]
    assert int(one_seed["seeds"]) == 1 and float(one_seed["mean"]) == pytest.approx(0.5)
    assert one_seed["std"] == "" and one_seed["iqm"] == ""  # no spread, no IQM from one seed

    md = (out / "final.md").read_text()
    assert "| goal | sipp | success_rate | 3 | 10k, 10k, 10k | 0.800 | 0.200 | 0.800 [" in md
    assert "| goal_tunnel | sipp | success_rate | 1 | 10k | 0.500 | – | – |" in md
    # Paper order of tasks: goal before goal_tunnel.
    assert md.index("| goal |") < md.index("| goal_tunnel |")


def test_final_value_is_weighted_by_episodes(tmp_path):
    run_dir = make_run(tmp_path, "r", "goal", "sipp", 0, [100, 900, 1000], [0.0, 0.0, 1.0],
                       episodes=[5, 1, 3])
    run = report.load_run(run_dir)
    # Last 20% of 1000 steps: rows at 900 (1 episode, 0.0) and 1000 (3 episodes, 1.0).
    assert report.final_value(run, 0.2) == pytest.approx(0.75)
    # Without new_episodes, the increments of the cumulative episodes column give the same weights.
    text = (run_dir / "metrics.csv").read_text().splitlines()
    header = text[0].split(",")
    keep = [i for i, c in enumerate(header) if c != "new_episodes"]
    (run_dir / "metrics.csv").write_text("\n".join(",".join(line.split(",")[i] for i in keep) for line in text) + "\n")
    assert report.final_value(report.load_run(run_dir), 0.2) == pytest.approx(0.75)


def test_unequal_length_runs_are_aligned_without_extrapolation(tmp_path):
    long = make_run(tmp_path, "long", "goal", "sipp", 0, [0, 1000, 2000], [0.0, 1.0, 1.0])
    short = make_run(tmp_path, "short", "goal", "sipp", 1, [0, 1000], [0.0, 0.5])
    runs = [report.load_run(long), report.load_run(short)]
    grid = report.step_grid(runs, 5)
    np.testing.assert_allclose(grid, [0, 500, 1000, 1500, 2000])
    np.testing.assert_allclose(report.interpolate_on_grid(runs[1], grid)[:3], [0.0, 0.25, 0.5])
    assert np.isnan(report.interpolate_on_grid(runs[1], grid)[3:]).all()
    mean, std, count = report.aligned_curves(runs, grid)
    np.testing.assert_array_equal(count, [2, 2, 2, 1, 1])
    np.testing.assert_allclose(mean, [0.0, 0.375, 0.75, 1.0, 1.0])
    np.testing.assert_allclose(std[:3], [0.0, np.std([0.5, 0.25], ddof=1), np.std([1.0, 0.5], ddof=1)])
    np.testing.assert_allclose(std[3:], 0.0)  # one run left: no spread drawn

    out = tmp_path / "report"
    assert main(["report", str(long), str(short), "--out", str(out)]) == 0
    (row,) = read_csv(out / "final.csv")
    assert row["live_steps_per_run"] == "2000;1000"  # the table says how far each went
    assert "2k, 1k" in (out / "final.md").read_text()


def test_smoothing_is_a_trailing_moving_average():
    np.testing.assert_allclose(report.smooth(np.array([0.0, 1.0, 2.0, 3.0]), 2), [0.0, 0.5, 1.5, 2.5])
    np.testing.assert_allclose(report.smooth(np.array([4.0, 2.0]), 1), [4.0, 2.0])


def test_curve_windows_weigh_rows_by_episodes_and_draw_nothing_from_too_few():
    """Issue 49: the first rows of a run hold the first episodes to finish, the short successes; a
    point needs as many finished episodes as the window is long, and each row counts by its episodes."""
    values = np.array([1.0, 1.0, 0.0, 0.0, 0.5])
    episodes = np.array([1, 1, 4, 4, 2])
    smoothed = report.smooth(values, 3, episodes, min_weight=3)
    assert np.isnan(smoothed[:2]).all()  # 1 and 2 episodes: not drawn
    np.testing.assert_allclose(smoothed[2:], [2 / 6, 1 / 9, 1 / 10])  # (1+1+0)/6, (1+0+0)/9, (0+0+1)/10
    run = report.Run(path=Path("r"), env_kind="arena", task="goal", agent="ppo", seed=0, metric="success_rate",
                     steps=np.array([10.0, 20, 30, 40, 50]), values=values, weights=episodes.astype(float),
                     last_step=50)
    curve = report.interpolate_on_grid(run, np.array([10.0, 25, 30, 50]), 3)
    assert np.isnan(curve[:2]).all() and curve[2] == pytest.approx(2 / 6) and curve[3] == pytest.approx(0.1)


def test_atari_report_sits_beside_the_quoted_paper_scores(tmp_path):
    steps = [10_000, 20_000, 30_000, 40_000]
    for seed, final in enumerate([100.0, 300.0]):
        make_run(tmp_path / "runs", f"rnd_{seed}", "Gravitar", "atari_rnd", seed, steps,
                 [0.0, 50.0, final, final], kind="atari")
    make_run(tmp_path / "runs", "rnd_sipp_0", "ALE/Gravitar-v5", "atari_rnd_sipp", 0, steps,
             [0.0, 50.0, 400.0, 400.0], kind="atari")
    out = tmp_path / "atari_report"
    assert main(["report", "--atari", str(tmp_path / "runs"), "--out", str(out),
                 "--final-fraction", "0.3"]) == 0
    assert (out / "atari_Gravitar.png").stat().st_size > 0
    assert (out / "atari_Gravitar.svg").stat().st_size > 0
    rows = read_csv(out / "atari.csv")
    assert [(r["game"], r["agent"]) for r in rows] == [("Gravitar", "RND"), ("Gravitar", "RND+SIPP")]
    rnd, rnd_sipp = rows
    assert float(rnd["score_mean"]) == pytest.approx(200.0)
    assert float(rnd["score_std"]) == pytest.approx(math.sqrt(2) * 100.0)
    assert rnd["frames_per_run"] == "160000;160000"  # live steps x 4
    assert rnd["paper_score_quoted"] == "3906" and rnd_sipp["paper_score_quoted"] == "4363"
    assert float(rnd_sipp["score_mean"]) == pytest.approx(400.0)
    md = (out / "atari.md").read_text()
    assert "quoted from the paper" in md
    assert "| Gravitar | RND | 2 | 200.0 | 141.4 | 160k, 160k | 3906 | ~2B |" in md


def test_bad_run_directories_get_clear_errors(tmp_path, capsys):
    empty = tmp_path / "empty"
    empty.mkdir()
    assert main(["report", str(empty), "--out", str(tmp_path / "o")]) == 2
    assert "no run directory here" in capsys.readouterr().err

    run = make_run(tmp_path, "r", "goal", "sipp", 0, [100], [0.5])
    (run / "metrics.csv").write_text("live_steps,episodes\n100,1\n")
    with pytest.raises(report.ReportError, match="no column 'success_rate'"):
        report.load_run(run)
    (run / "metrics.csv").write_text("live_steps,episodes,success_rate\n100,0,\n")
    with pytest.raises(report.ReportError, match="no numbers yet"):
        report.load_run(run)

    arena = make_run(tmp_path, "arena", "goal", "sipp", 0, [100], [0.5])
    assert main(["report", "--atari", str(arena), "--out", str(tmp_path / "o")]) == 2
    assert "Atari runs only" in capsys.readouterr().err


def test_runs_without_a_finished_episode_are_skipped_with_a_note(tmp_path, capsys):
    make_run(tmp_path, "a", "goal", "ppo", 0, [1000, 2000], [0.2, 0.4])
    young = make_run(tmp_path, "b", "goal", "ppo", 1, [1000, 2000], [0.0, 0.0])
    with open(young / "metrics.csv") as f:
        text = f.read().replace(",0.0,0.0,500.0", ",,0.0,500.0")  # success_rate empty: no episode yet
    (young / "metrics.csv").write_text(text)
    assert main(["report", str(tmp_path), "--out", str(tmp_path / "out")]) == 0
    assert "skipping" in capsys.readouterr().err
    rows = read_csv(tmp_path / "out" / "final.csv")
    assert len(rows) == 1 and int(rows[0]["seeds"]) == 1


def test_report_gives_p_replay_over_ppo_with_its_ci_and_performance_profiles(tmp_path, capsys):
    """rliable's probability of improvement from the runs' finals: of the 9 (REPLAY, PPO) pairs
    REPLAY wins 5 and ties 1, so P = 5.5 / 9; profiles are drawn for the task with 3 runs an agent."""
    steps = np.arange(1, 11) * 1000
    finals = {"sipp_replay": [0.2, 0.5, 0.9], "ppo": [0.1, 0.5, 0.6]}
    for agent, values in finals.items():
        for seed, final in enumerate(values):
            make_run(tmp_path / "runs", f"goal_{agent}_{seed}", "goal", agent, seed, steps, [final] * 10)
    for agent in finals:  # two seeds each: a probability of improvement, but no profile panel
        for seed in range(2):
            make_run(tmp_path / "runs", f"tunnel_{agent}_{seed}", "goal_tunnel", agent, seed, steps,
                     [0.3 + 0.1 * seed] * 10)
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    rows = {r["task"]: r for r in read_csv(out / "improvement.csv")}
    goal = rows["goal"]
    assert goal["label"] == "P(sipp_replay > ppo)" and (goal["agent_runs"], goal["baseline_runs"]) == ("3", "3")
    assert float(goal["probability"]) == pytest.approx(5.5 / 9)
    assert 0.0 <= float(goal["ci_low"]) <= float(goal["probability"]) <= float(goal["ci_high"]) <= 1.0
    assert float(goal["ci_low"]) < float(goal["ci_high"])
    assert float(rows["goal_tunnel"]["probability"]) == pytest.approx(0.5)  # identical runs: a coin flip
    assert f"goal: P(sipp_replay > ppo) = 0.61 [{float(goal['ci_low']):.2f}, {float(goal['ci_high']):.2f}]" in printed
    assert (out / "profiles.png").read_bytes()[:8] == b"\x89PNG\r\n\x1a\n"
    assert "goal_tunnel" not in (out / "profiles.svg").read_text()


def test_no_probability_of_improvement_or_profiles_without_both_agents(tmp_path, capsys):
    steps = np.arange(1, 11) * 1000
    for seed in range(3):
        make_run(tmp_path / "runs", f"goal_{seed}", "goal", "sipp_replay", seed, steps, [0.5] * 10)
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    assert "P(" not in capsys.readouterr().out
    assert not (out / "improvement.csv").exists()
    assert (out / "profiles.png").exists()  # one agent with 3 runs still has a profile


def test_every_agent_beside_ppo_gets_its_probability_of_improvement_and_a_profile(tmp_path, capsys):
    """Three agents on goal: P(sipp_replay > ppo) and P(sil_ppo > ppo), labelled with the agents'
    names; rnd_sipp beside rnd and sipp_replay beside sil_ppo too; every agent with 3 runs in the profile, one with 2 named as left out."""
    steps = np.arange(1, 11) * 1000
    finals = {"ppo": [0.1, 0.5, 0.6], "sipp_replay": [0.2, 0.5, 0.9], "sil_ppo": [0.5, 0.8, 0.9],
              "rnd": [0.1, 0.2], "rnd_sipp": [0.3, 0.4]}
    for agent, values in finals.items():
        for seed, final in enumerate(values):
            make_run(tmp_path / "runs", f"goal_{agent}_{seed}", "goal", agent, seed, steps, [final] * 10)
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    printed = capsys.readouterr().out
    rows = {(r["agent"], r["baseline"]): r for r in read_csv(out / "improvement.csv")}
    assert set(rows) == {("sipp_replay", "ppo"), ("sil_ppo", "ppo"), ("rnd", "ppo"), ("rnd_sipp", "ppo"),
                         ("rnd_sipp", "rnd"), ("sipp_replay", "sil_ppo")}  # the paper's other baseline too
    assert {r["label"] for r in rows.values()} >= {"P(sil_ppo > ppo)", "P(sipp_replay > ppo)", "P(rnd_sipp > rnd)"}
    assert float(rows["sil_ppo", "ppo"]["probability"]) == pytest.approx(7.5 / 9)  # 0.5, 0.8, 0.9 vs 0.1, 0.5, 0.6
    assert float(rows["sipp_replay", "ppo"]["probability"]) == pytest.approx(5.5 / 9)
    assert float(rows["rnd_sipp", "rnd"]["probability"]) == pytest.approx(1.0)
    for (agent, baseline), row in rows.items():
        assert f"goal: P({agent} > {baseline}) = {float(row['probability']):.2f} [" in printed
    svg = (out / "profiles.svg").read_text()
    for agent in ("ppo", "sipp_replay", "sil_ppo"):
        assert f"{agent} (3 runs)" in svg
    assert "not shown: rnd, rnd_sipp" in svg and "rnd (2 runs)" not in svg


def test_confidence_intervals_do_not_depend_on_numpy_global_state():
    """rliable resamples with np.random.choice whatever random_state says: report seeds it,
    so the same runs give the same CIs in every process (and leaves the global state alone)."""
    import numpy as np

    from sipp_pomdp.run.report import iqm_confidence_interval

    x = np.array([0.1, 0.5, 0.9, 0.0, 0.3, 0.7])
    found = []
    for seed in (1, 2):
        np.random.seed(seed)
        before = np.random.get_state()[1].copy()
        found.append(iqm_confidence_interval(x))
        assert (np.random.get_state()[1] == before).all()
    assert found[0] == found[1]


def test_report_says_which_code_and_replay_rules_trained_each_group(tmp_path):
    """A table must not mix the cut-episode REPLAY (draw=segment, up to f8bbfa1) with
    the whole one: final.md and runs.csv name each group's commits and replay.draw / replay.ties."""
    from sipp_pomdp.run import provenance

    steps = [500, 1000]
    whole = make_run(tmp_path / "runs", "whole", "goal", "sipp_replay", 0, steps, [0.5, 1.0])
    cut = make_run(tmp_path / "runs", "cut", "goal", "sipp_replay", 1, steps, [0.5, 1.0])
    make_run(tmp_path / "runs", "base", "goal", "ppo", 0, steps, [0.5, 1.0])
    replay = resolve_config("sipp_replay", "arena", "goal", 0)["agent"]["replay"]
    for run, change in ((whole, {}), (cut, {"draw": "segment"})):
        config = yaml.safe_load((run / "config.yaml").read_text())
        config["agent"]["replay"] = {**replay, **change}
        if change:
            del config["agent"]["replay"]["ties"]  # the segment draw's runs predate ties
        (run / "config.yaml").write_text(yaml.safe_dump(config))
    provenance.record(whole, 0, 0)
    commit = provenance.code_version()
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    md = (out / "final.md").read_text()
    line = next(x for x in md.splitlines() if x.startswith("- goal / sipp_replay:"))
    assert "draw=episode, ties=newest; draw=segment, ties=shortest **(mixed REPLAY rules)**" in line
    assert (commit["commit"][:7] if commit["commit"] else "v") in line
    assert "- goal / ppo: commit unknown (no provenance.yaml); replay off" in md
    rows = {r["run_dir"].split("/")[-1]: r for r in read_csv(out / "runs.csv")}
    assert rows["cut"]["replay"] == "draw=segment, ties=shortest" and rows["cut"]["commits"] == ""
    assert rows["whole"]["replay"] == "draw=episode, ties=newest" and rows["whole"]["commits"]


def test_runs_csv_names_runs_inside_the_report_folder_relative_to_it(tmp_path):
    """A report kept with its runs (docs/results/hard_tasks/ holds runs/ and the report) must not
    record the machine it was made on: runs.csv names those runs from the report's folder, and runs
    elsewhere by their absolute path."""
    steps = [500, 1000]
    kept = tmp_path / "results"
    make_run(kept / "runs", "inside", "goal", "ppo", 0, steps, [0.5, 1.0])
    outside = make_run(tmp_path / "elsewhere", "outside", "goal", "ppo", 1, steps, [0.5, 1.0])
    assert main(["report", str(kept / "runs"), str(outside), "--out", str(kept)]) == 0
    rows = {r["seed"]: r["run_dir"] for r in read_csv(kept / "runs.csv")}
    assert rows == {"0": "runs/inside", "1": str(outside.resolve())}


def test_replay_diagnostics_show_whole_replays_and_the_buffer_over_time(tmp_path):
    """replay.md / replay.csv: when the buffer first held an episode, the replay share, the reward
    per completed replay (a replay cut before its rewarding step would pull it below 1), and the
    stored episodes' length and age, per quarter of the run."""
    from sipp_pomdp.run.diagnostics import diagnostics_tables, run_diagnostics

    run = make_run(tmp_path / "runs", "r", "goal", "sipp_replay", 0, [100, 200, 300, 400], [0, 1, 1, 1])
    config = yaml.safe_load((run / "config.yaml").read_text())
    config["agent"]["replay"] = resolve_config("sipp_replay", "arena", "goal", 0)["agent"]["replay"]
    (run / "config.yaml").write_text(yaml.safe_dump(config))
    columns = ["live_steps", "success_rate", "new_episodes", "replay_fraction", "buffer_size", "replays_completed",
               "replay_reward_per_episode", "buffer_mean_length", "buffer_mean_age"]
    rows = [[100, 0, 1, 0.0, 0, 0, "", "", ""], [200, 1, 1, 0.1, 2, 1, 1.0, 300, 50],
            [300, 1, 1, 0.3, 3, 3, 1.0, 320, 80], [400, 1, 1, 0.2, 3, 2, 0.5, 340, 120]]
    (run / "metrics.csv").write_text("\n".join(",".join(map(str, r)) for r in [columns] + rows) + "\n")
    d = run_diagnostics(run)
    assert d["first_stored"] == 200
    assert [s["replays"] for s in d["stretches"]] == [0, 1, 3, 2]
    assert [s["replay_share"] for s in d["stretches"]] == [0.0, 0.1, 0.3, 0.2]
    assert d["stretches"][-1]["reward_per_replay"] == 0.5 and d["stretches"][2]["reward_per_replay"] == 1.0
    assert (d["stretches"][-1]["stored_length"], d["stretches"][-1]["stored_age"]) == (340, 120)
    md, text = diagnostics_tables([report.load_run(run)])
    assert "| r | 200 | 100 | 0 | 0.00 | – |" in md and text.splitlines()[0].startswith("run,task,agent")
    assert diagnostics_tables([report.load_run(make_run(tmp_path / "b", "p", "goal", "ppo", 0, [1], [0]))]) is None


def test_sample_efficiency_separates_agents_that_tie_at_the_ceiling(tmp_path, capsys):
    """Both agents end at 1.0, so the final values tie (P = 0.5); REPLAY learns at 20k live steps and
    PPO at 60k, so the area under the curve and the steps to 0.9 tell them apart (P = 1.0)."""
    steps = np.arange(1, 101) * 1000
    learned_at = {"sipp_replay": [20_000, 25_000, 30_000], "ppo": [60_000, 65_000, 70_000]}
    for agent, starts in learned_at.items():
        for seed, start in enumerate(starts):
            make_run(tmp_path / "runs", f"{agent}_{seed}", "goal_occluded_tunnel", agent, seed, steps,
                     [float(s >= start) for s in steps], episodes=[10] * len(steps))
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    final = {r["agent"]: r for r in read_csv(out / "improvement.csv")}
    assert float(final["sipp_replay"]["probability"]) == pytest.approx(0.5)
    runs = {(r["agent"], r["seed"]): r for r in read_csv(out / "efficiency.csv")}
    for agent, starts in learned_at.items():
        for seed, start in enumerate(starts):
            row = runs[agent, str(seed)]
            # 0 until start - 1000, 1 from start, linear between: the area lost is (start - 2000) + 500
            assert float(row["auc"]) == pytest.approx(1 - (start - 1500) / 99_000)
            # 10 episodes a row: the trailing 50 are 5 rows, 0.5 after 3 rows of success, 0.9 after 5
            assert int(row["live_steps_to_0.5"]) == start + 2000
            assert int(row["live_steps_to_0.9"]) == start + 4000
    text = (out / "efficiency.md").read_text()
    assert "goal_occluded_tunnel: P(sipp_replay > ppo) = 1.00 [1.00, 1.00]" in text
    (faster,) = read_csv(out / "efficiency_improvement.csv")
    assert faster["label"] == "P(sipp_replay > ppo)" and float(faster["probability"]) == 1.0
    assert "| 22k, 27k, 32k | 24k, 29k, 34k |" in text


def test_zoom_plots_the_early_steps_where_agents_part_and_leaves_the_tables_alone(tmp_path, capsys):
    """Agents that end alike at 1M but learn at 20k and 60k: --zoom 100000 also draws the curves over
    the first 100k live steps only, with every grid point inside them; the tables are those of a
    report without it."""
    steps = np.arange(1, 1001) * 1000
    for agent, start in {"sipp_replay": 20_000, "ppo": 60_000}.items():
        make_run(tmp_path / "runs", agent, "goal_occluded_tunnel", agent, 0, steps,
                 [float(s >= start) for s in steps], episodes=[10] * len(steps))
    runs = [report.load_run(d) for d in sorted((tmp_path / "runs").iterdir())]
    grid = report.step_grid(runs, 200, until=100_000)
    assert len(grid) == 200 and grid[0] == 1000 and grid[-1] == 100_000
    assert report.step_grid(runs, 200, until=5e6)[-1] == 1e6  # no farther than the runs went
    plain, zoomed = tmp_path / "plain", tmp_path / "zoomed"
    assert main(["report", str(tmp_path / "runs"), "--out", str(plain)]) == 0
    assert main(["report", str(tmp_path / "runs"), "--out", str(zoomed), "--zoom", "100000"]) == 0
    assert (zoomed / "curves_to_100k.png").stat().st_size > 0 and (zoomed / "curves_to_100k.svg").exists()
    assert not (plain / "curves_to_100k.png").exists()
    for name in ("final.md", "final.csv", "efficiency.md", "efficiency.csv"):
        assert (zoomed / name).read_text() == (plain / name).read_text()
    capsys.readouterr()
    assert main(["report", str(tmp_path / "runs"), "--out", str(zoomed), "--zoom", "0"]) == 2
    assert "--zoom takes a positive number" in capsys.readouterr().err


def test_auc_is_taken_over_the_live_steps_every_run_of_the_task_reached(tmp_path):
    """A run that went further is cut to the shortest run's reach: its success after 10k does not
    count, so an agent cannot win on AUC by having run longer."""
    short = make_run(tmp_path / "runs", "short", "goal", "ppo", 0, [1000, 10_000], [0.5, 0.5])
    long = make_run(tmp_path / "runs", "long", "goal", "sipp_replay", 0, [1000, 10_000, 100_000], [0.5, 0.5, 1.0])
    groups = report.group_runs([report.load_run(short), report.load_run(long)])
    found = {e.auc.agent: e for e in report.efficiencies(groups)}
    assert found["sipp_replay"].window == found["ppo"].window == (1000.0, 10_000.0)
    assert found["sipp_replay"].auc.finals[0] == pytest.approx(0.5)
    assert found["sipp_replay"].reached == [{0.5: None, 0.9: None}]  # one episode a row: never 50


def test_steps_to_success_takes_whole_rows_of_the_trailing_episodes(tmp_path):
    """30 failures, then 30 and 30 successes: the trailing 50 episodes reach 0.5 with the second row
    (rows 1-2 hold 60 episodes, 30 won) and 0.9 with the third (rows 2-3: 60 of 60)."""
    path = make_run(tmp_path, "run", "goal", "ppo", 0, [100, 200, 300], [0.0, 1.0, 1.0], episodes=[30, 30, 30])
    run = report.load_run(path)
    assert report.steps_to_success(run, 0.5) == 200
    assert report.steps_to_success(run, 0.9) == 300
    assert report.steps_to_success(run, 0.9, episodes=90) is None  # all 90 hold a third of failures


def test_curve_legends_sit_under_their_panels_and_cover_no_curve(tmp_path):
    """Curves that cross mid-panel, where matplotlib's loc="best" had put the legend across them (the
    hard tasks' curves_to_300k.png): each panel's legend lies under its own panel and outside every
    panel, in a figure of one row (two panels) and of two rows (five panels and one)."""
    from sipp_pomdp.run.report.plots import curves_figure

    steps = np.arange(1, 101) * 1000
    curves = {"ppo": np.linspace(0.4, 1.0, 100), "sipp_replay": np.linspace(0.0, 1.0, 100) ** 2,
              "sil_ppo": np.clip(np.linspace(-0.5, 1.5, 100), 0, 1)}
    for task in ("goal_occluded_tunnel", "goal_on_wall", "goal", "goal_tunnel", "goal_behind_wall", "t6"):
        for agent, values in curves.items():
            make_run(tmp_path / "runs", f"{task}-{agent}", task, agent, 0, steps, values)
    runs = [report.load_run(d) for d in sorted((tmp_path / "runs").iterdir())]
    for tasks in (2, 6):  # one row; two rows (five panels a row)
        kept = sorted({r.task for r in runs})[:tasks]
        groups = {(r.task, r.agent): [r] for r in runs if r.task in kept}
        plt, fig = curves_figure(groups)
        fig.tight_layout()  # as the report lays it out before saving
        fig.canvas.draw()
        panels = [ax for ax in fig.axes if ax.get_visible()]
        assert len(panels) == tasks
        for ax in panels:
            legend = ax.get_legend().get_window_extent()
            assert sorted(t.get_text() for t in ax.get_legend().get_texts()) == sorted(f"{a} (n=1)" for a in curves)
            assert not any(legend.overlaps(other.get_window_extent()) for other in panels)
            assert legend.y1 < ax.get_window_extent().y0  # under its own panel
        plt.close(fig)


def test_trained_with_flags_a_group_whose_runs_differ_in_precision(tmp_path):
    """train.precision: auto gave bf16 on one CPU kind and fp32 on another within one grid (issue 49)."""
    steps = [1000, 2000]
    for seed, precision in ((0, "fp32"), (1, "bf16"), (2, "bf16")):
        run = make_run(tmp_path / "runs", f"r{seed}", "goal", "sipp_replay", seed, steps, [0.5, 1.0])
        config = yaml.safe_load((run / "config.yaml").read_text())
        config["train"] = {**(config.get("train") or {}), "precision": precision}
        (run / "config.yaml").write_text(yaml.safe_dump(config))
    make_run(tmp_path / "runs", "base", "goal", "ppo", 0, steps, [0.5, 1.0])
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    md = (out / "final.md").read_text()
    line = next(x for x in md.splitlines() if x.startswith("- goal / sipp_replay:"))
    assert line.endswith("precision bf16, fp32 **(mixed precision: bf16 seeds 1, 2; fp32 seed 0)**")
    assert "mixed precision" not in next(x for x in md.splitlines() if x.startswith("- goal / ppo:"))
    rows = {r["run_dir"].split("/")[-1]: r for r in read_csv(out / "runs.csv")}
    assert rows["r1"]["precision"] == "bf16" and rows["r0"]["precision"] == "fp32"


def test_a_panel_short_of_figure_9s_axis_says_how_far_it_got():
    from sipp_pomdp.run.report.plots import panel_title

    assert panel_title("goal_occluded_tunnel", 1_000_960) == "goal occluded tunnel\n(1M of the paper's 2M)"
    assert panel_title("goal_on_wall", 1_000_960) == "goal on wall"  # at the paper's 1M
    assert panel_title("Hopper-v4", 10) == "Hopper-v4"


def test_across_tasks_scores_are_normalised_from_random_to_the_best_run(tmp_path):
    """Issue 47/48: the IQM of (final - random) / (best - random) over every run of every task, and
    P(agent > baseline) over all tasks as the mean of the per-task probabilities (rliable)."""
    import json

    from sipp_pomdp.run.report.aggregate import aggregate, read_random_scores
    from sipp_pomdp.run.report.stats import summarize

    steps = [1000, 2000]
    finals = {("A", "ppo_mlp"): [10, 20, 30], ("A", "sipp_replay_mlp"): [30, 40, 50],
              ("B", "ppo_mlp"): [1, 2, 3], ("B", "sipp_replay_mlp"): [0, 1, 2], ("B", "sil_ppo_mlp"): [5, 5, 5]}
    summaries = []
    for (task, agent), values in finals.items():
        runs = [report.load_run(make_run(tmp_path / "runs", f"{task}-{agent}-{i}", task, agent, i, steps, [v, v],
                                         kind="gym")) for i, v in enumerate(values)]
        summaries.append(summarize(task, agent, runs, 0.5))
    for task, score in (("A", 10.0), ("B", 0.0)):
        (tmp_path / f"random_{task}.json").write_text(json.dumps(
            {"summary": {"env": task, "mean_return": score, "success_rate": 0.5}, "episodes": []}))
    found, pairs, bounds, notes = aggregate(summaries, read_random_scores([tmp_path]))
    assert bounds == {"A": (10.0, 50.0), "B": (0.0, 5.0)}  # random 0, the best run 1; episode_return, not success
    replay = next(a for a in found if a.agent == "sipp_replay_mlp")
    np.testing.assert_allclose(np.sort(replay.scores, axis=0), [[0.5, 0.0], [0.75, 0.2], [1.0, 0.4]])
    assert replay.low <= replay.iqm <= replay.high and replay.runs_per_task == 3
    assert "sil_ppo_mlp: no runs on A; not aggregated" in notes
    p = next(x for x in pairs if x.label == "P(sipp_replay_mlp > ppo_mlp)")
    # task A: every replay run beats every PPO run but 30 = 30 (8.5 of 9); task B: 1 of 9 wins, 2 ties (2 of 9)
    assert p.probability == pytest.approx((8.5 / 9 + 2 / 9) / 2)


def test_approach_table_counts_successes_and_the_climb_per_100k_live_steps(tmp_path):
    """Issue 50: goal on wall's runs never succeed, so per 100k steps the table gives the successes, the first,
    how high the episodes climbed and how near they came, and RND's intrinsic reward."""
    run = make_run(tmp_path / "runs", "wall", "goal_on_wall", "rnd_sipp", 0, [50_000, 150_000, 200_000], [0, 0, 0])
    with open(run / "metrics.csv", "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["live_steps", "episodes", "new_episodes", "success_rate", "episode_return", "episode_highest",
                    "episode_closest", "intrinsic_reward"])
        w.writerow([50_000, 4, 4, 0.0, 0.0, 0.5, 9.0, 0.02])
        w.writerow([100_000, 8, 4, 0.0, 0.0, 2.0, 6.0, 0.04])
        w.writerow([150_000, 12, 4, 0.25, 0.25, 2.1, 0.0, 0.01])
        w.writerow([200_000, 14, 2, 0.5, 0.5, 1.0, 3.0, ""])
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    rows = read_csv(out / "approach.csv")
    assert [(r["until"], r["episodes"], r["successes"], r["highest"], r["closest"]) for r in rows] == [
        ("100000", "8", "0", "2.0", "6.0"), ("200000", "6", "2", "2.1", "0.0")]
    assert rows[0]["first_success"] == "150000.0"
    assert float(rows[0]["intrinsic_reward"]) == pytest.approx(0.03) and float(rows[1]["intrinsic_reward"]) == 0.01
    assert "| wall | 150k | 100k | 8 | 0 | 2.00 | 6.00 | 0.0300 |" in (out / "approach.md").read_text()


def test_by_splits_an_agents_runs_into_an_ablation_tables_rows(tmp_path, capsys):
    """Figure 11's ablation: REPLAY's runs at three epsilons, the 0.3 ones from the main grid."""
    steps = [1000, 2000]
    finals = {0.1: [1.0, 2.0, 3.0], 0.3: [10.0, 11.0, 12.0], 0.5: [20.0, 21.0, 22.0]}
    for prob, values in finals.items():
        for seed, final in enumerate(values):
            run = make_run(tmp_path / "runs", f"eps{prob}-s{seed}", "PointMaze_Medium_Diverse_GR-v3",
                           "sipp_replay_mlp", seed, steps, [0.0, final], kind="gym")
            config = yaml.safe_load((run / "config.yaml").read_text())
            config["agent"]["replay"] = {"enabled": True, "prob": prob}
            (run / "config.yaml").write_text(yaml.safe_dump(config))
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out), "--by", "replay.prob"]) == 0
    rows = {r["agent"]: r for r in read_csv(out / "final.csv")}
    assert set(rows) == {f"sipp_replay_mlp replay.prob={p}" for p in finals}
    for prob, values in finals.items():
        assert float(rows[f"sipp_replay_mlp replay.prob={prob}"]["mean"]) == pytest.approx(np.mean(values))
    # the full key works as well; a key a run lacks names the file and the key
    assert main(["report", str(tmp_path / "runs"), "--out", str(out), "--by", "agent.replay.prob"]) == 0
    capsys.readouterr()
    assert main(["report", str(tmp_path / "runs"), "--out", str(out), "--by", "match.prob"]) == 2
    err = capsys.readouterr().err
    assert "config.yaml: --by match.prob: no agent.match in this run's config" in err


def test_priority_table_shows_flat_priorities_and_a_stale_stored_episode(tmp_path):
    """Issue 47: where MATCH does not win, say why from its diagnostics."""
    run = make_run(tmp_path / "runs", "Hopper-v4-sipp_match-seed0", "Hopper-v4", "sipp_match", 0,
                   [1000 * k for k in range(1, 9)], [10.0] * 8, kind="gym")
    rows = read_csv(run / "metrics.csv")
    stored = [5, 8, 8, 9, 9, 9, 9, 9]  # first stored by row 1, replaced at rows 2 and 4, then stale
    for k, row in enumerate(rows):
        row.update(iteration=k + 1, wall_time=2.0 * (k + 1), priority_epochs=0.2 if k % 2 else 0.0,
                   priority_ess=0.9, match_return=stored[k], match_age=1000 * (k + 1), match_ot_cost=0.1,
                   match_sinkhorn_iters=50, match_sinkhorn_seconds=0.5)
    with open(run / "metrics.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows(rows)
    make_run(tmp_path / "runs", "Hopper-v4-ppo_mlp-seed0", "Hopper-v4", "ppo_mlp", 0, [1000, 2000], [1.0, 2.0],
             kind="gym")  # no priority columns: not in the table
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0
    table = read_csv(out / "priority.csv")
    assert [r["run"] for r in table] == ["Hopper-v4-sipp_match-seed0"] * 4  # 4 stretches of 2 rows
    assert [int(float(r["replaced"])) for r in table] == [1, 1, 0, 0]
    assert [float(r["stored_return"]) for r in table] == [8, 9, 9, 9]
    for r in table:
        assert float(r["priority_epochs"]) == pytest.approx(0.1)
        assert float(r["ess"]) == pytest.approx(0.9)
        assert float(r["live_return"]) == pytest.approx(10.0)
        assert float(r["sinkhorn_share"]) == pytest.approx(0.5 * 2 / 4.0)  # 2 rollouts, 4 s of wall time
    assert "Hopper-v4-sipp_match-seed0" in (out / "priority.md").read_text()


def test_tasks_table_puts_random_finals_aucs_and_both_probabilities_on_one_row(tmp_path):
    """Issue 49's five-task table: per task the random rate, both agents' final and AUC, and P() on each."""
    import json

    steps = [1000, 2000, 3000, 4000]
    curves = {"ppo": [[0.0, 0.2, 0.4, 0.4]] * 3, "sipp_replay": [[0.5, 1.0, 1.0, 1.0]] * 3}
    for agent, runs in curves.items():
        for seed, values in enumerate(runs):
            make_run(tmp_path / "runs", f"goal-{agent}-{seed}", "goal", agent, seed, steps, values)
    (tmp_path / "random.json").write_text(json.dumps(
        {"summary": {"env": "goal", "mean_return": 0.3, "success_rate": 0.25}, "episodes": []}))
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out), "--random", str(tmp_path / "random.json")]) == 0
    (row,) = read_csv(out / "tasks.csv")
    assert (row["task"], row["agent"], row["baseline"], float(row["random"])) == ("goal", "sipp_replay", "ppo", 0.25)
    assert float(row["agent_final"]) == pytest.approx(1.0) and float(row["baseline_final"]) == pytest.approx(0.4)
    assert float(row["agent_auc"]) > float(row["baseline_auc"])
    assert float(row["p_final"]) == 1.0 and float(row["p_auc"]) == 1.0
    assert "| goal | 0.250 | sipp_replay vs ppo |" in (out / "tasks.md").read_text()


def test_metric_reports_pointmazes_success_instead_of_its_return(tmp_path, capsys):
    """Issue 48 asks for PointMaze's curves and finals of success beside those of return."""
    steps = [1000, 2000]
    for seed, (ret, success) in enumerate([(100.0, 0.5), (200.0, 1.0)]):
        make_run(tmp_path / "runs", f"maze{seed}", "PointMaze_Open_Diverse_G-v3", "ppo_mlp", seed, steps,
                 [ret, ret], kind="gym")
        path = tmp_path / "runs" / f"maze{seed}" / "metrics.csv"
        rows = read_csv(path)
        for row in rows:
            row["success_rate"] = success
        with open(path, "w", newline="") as f:
            writer = csv.DictWriter(f, fieldnames=list(rows[0]))
            writer.writeheader()
            writer.writerows(rows)
    out = tmp_path / "report"
    assert main(["report", str(tmp_path / "runs"), "--out", str(out), "--metric", "success_rate"]) == 0
    (row,) = read_csv(out / "final.csv")
    assert row["metric"] == "success_rate" and float(row["mean"]) == pytest.approx(0.75)
    assert main(["report", str(tmp_path / "runs"), "--out", str(out)]) == 0  # the return, by default
    (row,) = read_csv(out / "final.csv")
    assert row["metric"] == "episode_return" and float(row["mean"]) == pytest.approx(150.0)
    # an env that reports no success (MuJoCo) says so instead of reporting nothing
    hopper = make_run(tmp_path / "mujoco", "hopper", "Hopper-v4", "ppo_mlp", 0, steps, [1.0, 2.0], kind="gym")
    rows = read_csv(hopper / "metrics.csv")
    with open(hopper / "metrics.csv", "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=list(rows[0]))
        writer.writeheader()
        writer.writerows([{**row, "success_rate": ""} for row in rows])
    capsys.readouterr()
    assert main(["report", str(tmp_path / "mujoco"), "--out", str(out), "--metric", "success_rate"]) == 2
    assert "column 'success_rate' is empty though episodes finished" in capsys.readouterr().err
