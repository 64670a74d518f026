"""`sipp-pomdp train` on the real goal task: the run directory, resume after
SIGKILL, refusing a different config; presets and --set."""

import csv
import os
import signal
import subprocess
import sys
import time
from pathlib import Path

import numpy as np
import pytest
import torch
import yaml

from sipp_pomdp.agent import load_policy
from sipp_pomdp.agent.config import LAST_SEGMENT_COMMIT, ConfigError
from sipp_pomdp.run.config import available_presets, presets_dir, resolve_config
from sipp_pomdp.run.rundir import BASE_COLUMNS, SIL_COLUMNS

TINY = ["--task", "goal", "--num-envs", "2", "--set", "ppo.n_steps=64", "--set", "ppo.epochs=1",
        "--set", "train.checkpoint_every=128", "--no-progress"]


def _train(*args, **kwargs) -> subprocess.CompletedProcess:
    return subprocess.run([sys.executable, "-m", "sipp_pomdp", "train", *args], capture_output=True, text=True,
                          timeout=600, **kwargs)


def _rows(run_dir: Path) -> list[dict]:
    with open(run_dir / "metrics.csv", newline="") as f:
        return list(csv.DictReader(f))


@pytest.fixture(scope="module")
def short_run(tmp_path_factory) -> Path:
    run_dir = tmp_path_factory.mktemp("runs") / "goal-sipp_replay"
    result = _train(*TINY, "--agent", "sipp_replay", "--steps", "256", "--run-dir", str(run_dir))
    assert result.returncode == 0, result.stderr
    return run_dir


def test_short_train_on_goal_writes_every_artifact(short_run):
    config = yaml.safe_load((short_run / "config.yaml").read_text())
    assert config["env"] == {"kind": "arena", "name": "goal", "decision_period": 3, "frame_skip": 2, "max_steps": 1000,
                             "reward": "binary", "quality": "fast", "frame_stack": 4}
    assert config["agent"]["name"] == "sipp_replay" and config["agent"]["replay"]["enabled"] is True
    assert config["agent"]["ppo"]["n_steps"] == 64 and config["total_steps"] == 256 and config["num_envs"] == 2
    from sipp_pomdp.agent.precision import resolve

    assert config["train"]["precision"] == resolve("auto", "cpu")[0]  # recorded as decided, never "auto"
    rows = _rows(short_run)
    assert [int(r["live_steps"]) for r in rows] == [128, 256]
    assert set(BASE_COLUMNS) <= set(rows[0])
    for key in ("loss", "policy_loss", "value_loss", "entropy", "sps", "replay_fraction", "buffer_size",
                "replays_completed"):
        assert float(rows[-1][key]) == float(rows[-1][key])  # a number, not empty
    for row in rows:  # REPLAY's diagnostics: empty exactly when there is nothing to average
        assert (row["buffer_mean_length"] == "") == (row["buffer_mean_age"] == "") == (int(row["buffer_size"]) == 0)
        assert (row["replay_reward_per_episode"] == "") == (int(row["replays_completed"]) == 0)
    assert list((short_run / "tb").glob("events.out.tfevents.*"))
    assert (short_run / "videos").is_dir()
    steps = sorted(p.name for p in (short_run / "checkpoints").glob("step_*.pt"))
    assert steps == ["step_000000128.pt", "step_000000256.pt"]
    for name in ["final.pt", "checkpoints/latest.pt", "checkpoints/step_000000256.pt"]:
        state = torch.load(short_run / name, weights_only=True)  # tensors and plain Python only
        assert state["live_steps"] == 256 and state["config"] == config
    assert not list(short_run.rglob(".*.tmp*"))


def test_trained_policy_loads_and_acts(short_run):
    policy, config = load_policy(short_run)
    assert config["env"]["name"] == "goal"
    obs = np.zeros((3, 4, 84, 84, 3), np.uint8)
    actions = policy.act(obs)
    assert actions.shape == (3,) and actions.dtype.kind == "i" and ((0 <= actions) & (actions < 9)).all()
    assert (policy.act(obs, deterministic=True) == policy.act(obs, deterministic=True)).all()


def test_existing_run_dir_is_not_overwritten(short_run):
    before = (short_run / "metrics.csv").read_text()
    result = _train(*TINY, "--steps", "256", "--run-dir", str(short_run))
    assert result.returncode == 2 and "--resume" in result.stderr
    assert (short_run / "metrics.csv").read_text() == before


def test_resume_refuses_a_different_config(short_run):
    result = _train("--resume", str(short_run), "--set", "ppo.lr=0.5", "--no-progress")
    assert result.returncode == 2
    assert "different config" in result.stderr and "agent.ppo.lr" in result.stderr
    result = _train("--resume", str(short_run), "--agent", "ppo", "--no-progress")
    assert result.returncode == 2 and "agent.replay.enabled" in result.stderr


def test_resume_of_a_finished_run_changes_nothing(short_run):
    before = (short_run / "metrics.csv").read_text()
    result = _train("--resume", str(short_run), "--no-progress")
    assert result.returncode == 0, result.stderr
    assert (short_run / "metrics.csv").read_text() == before


def test_a_run_in_training_is_refused_to_train_but_read_by_evaluate(short_run, tmp_path):
    from sipp_pomdp.run.rundir import lock_run_dir

    arena = tmp_path / "short.yaml"  # ten steps an episode: the point is reading the run, not playing
    arena.write_text("!ArenaConfig\narenas:\n  0: !Arena\n    t: 10\n    items:\n    - !Item {name: GoodGoal}\n")
    with lock_run_dir(short_run):  # as the train of another terminal holds it
        result = _train("--resume", str(short_run), "--no-progress")
        assert result.returncode == 1 and f"(PID {os.getpid()})" in result.stderr
        result = subprocess.run([sys.executable, "-m", "sipp_pomdp", "evaluate", str(short_run), "--arena", str(arena),
                                 "--episodes", "1", "--num-envs", "1"], capture_output=True, text=True, timeout=300)
        assert result.returncode == 0, result.stderr


def test_metrics_record_the_resident_memory_of_the_training_process_and_its_env_workers(short_run):
    """Issue 25 item 5: rss_mb in every row, a positive number of MB."""
    rows = _rows(short_run)
    assert rows and all(float(r["rss_mb"]) > 0 for r in rows), [r["rss_mb"] for r in rows]


def test_tree_rss_counts_the_processes_below_this_one():
    from sipp_pomdp.run.train import tree_rss_mb

    if not os.path.isdir("/proc"):
        pytest.skip("no /proc here: rss_mb is empty")
    alone = tree_rss_mb()
    child = subprocess.Popen([sys.executable, "-c", "import sys, time\nb = b'x' * (200 * 2**20)\n"
                              "print('ready', flush=True)\ntime.sleep(60)"], stdout=subprocess.PIPE, text=True)
    try:
        assert child.stdout.readline().strip() == "ready"
        assert tree_rss_mb() - alone > 190  # the child's 200 MB, touched
        assert 190 < tree_rss_mb(child.pid) < 300  # the child alone
    finally:
        child.kill()
        child.wait()


def _train_and_signal(args: list[str], run_dir: Path, signum: int) -> tuple[int, str]:
    """Start `train ARGS`, send it ``signum`` once it has written two metrics rows, and return its
    exit code and stderr."""
    proc = subprocess.Popen([sys.executable, "-m", "sipp_pomdp", "train", *args],
                            stdout=subprocess.DEVNULL, stderr=subprocess.PIPE, text=True)
    try:
        deadline = time.monotonic() + 300
        while time.monotonic() < deadline and proc.poll() is None:
            if (run_dir / "metrics.csv").exists() and len(_rows(run_dir)) >= 2:
                break
            time.sleep(0.1)
        assert proc.poll() is None, proc.stderr.read()
        os.kill(proc.pid, signum)
        _, stderr = proc.communicate(timeout=120)
    finally:
        if proc.poll() is None:
            proc.kill()
    return proc.returncode, stderr


def _train_and_kill(run_dir: Path) -> None:
    args = [*TINY, "--agent", "sipp_replay", "--steps", "512", "--run-dir", str(run_dir)]
    returncode, _ = _train_and_signal(args, run_dir, signal.SIGKILL)
    assert returncode == -signal.SIGKILL
    assert not (run_dir / "final.pt").exists()


def _resume_gives_one_continuous_metrics_csv(run_dir: Path) -> subprocess.CompletedProcess:
    result = _train("--resume", str(run_dir), "--no-progress")
    assert result.returncode == 0, result.stderr
    steps = [int(r["live_steps"]) for r in _rows(run_dir)]
    assert steps == [128, 256, 384, 512]  # no row lost, none twice
    assert (run_dir / "metrics.csv").read_text().count("live_steps") == 1
    assert torch.load(run_dir / "final.pt", weights_only=True)["live_steps"] == 512
    return result


def test_sigkill_then_resume_gives_one_continuous_metrics_csv(tmp_path):
    run_dir = tmp_path / "killed"
    _train_and_kill(run_dir)
    _resume_gives_one_continuous_metrics_csv(run_dir)


def test_sigkill_then_resume_with_a_corrupt_latest_falls_back_to_the_previous_checkpoint(tmp_path):
    run_dir = tmp_path / "corrupt"
    _train_and_kill(run_dir)
    latest = run_dir / "checkpoints" / "latest.pt"
    assert (run_dir / "checkpoints" / "previous.pt").exists()
    latest.write_bytes(latest.read_bytes()[:1000])  # a disk fault or a copy cut short
    result = _resume_gives_one_continuous_metrics_csv(run_dir)
    assert str(latest) in result.stderr and "resuming from the previous checkpoint" in result.stderr


def test_sigterm_stops_at_the_iteration_end_with_a_checkpoint_that_resume_goes_on_from(tmp_path):
    """A sweep's or a scheduler's stop loses at most one iteration: SIGTERM mid-run writes latest.pt
    at the iteration's end (no periodic checkpoint falls due here) and exits 143; resume continues
    from it with one continuous metrics.csv."""
    run_dir = tmp_path / "stopped"
    args = [*TINY, "--agent", "sipp_replay", "--steps", "1280", "--set", "train.checkpoint_every=100000",
            "--run-dir", str(run_dir)]
    returncode, stderr = _train_and_signal(args, run_dir, signal.SIGTERM)
    assert returncode == 143, stderr
    rows = _rows(run_dir)
    stopped_at = int(rows[-1]["live_steps"])
    assert 256 <= stopped_at < 1280 and not (run_dir / "final.pt").exists()
    assert f"stopped at {stopped_at:,} live steps with a checkpoint" in stderr and "--resume" in stderr
    assert "Traceback" not in stderr
    latest = torch.load(run_dir / "checkpoints" / "latest.pt", weights_only=True)
    assert latest["live_steps"] == stopped_at  # the iteration it stopped in, not the start (0)
    assert not list((run_dir / "checkpoints").glob("step_*.pt"))
    result = _train("--resume", str(run_dir), "--no-progress")
    assert result.returncode == 0, result.stderr
    assert [int(r["live_steps"]) for r in _rows(run_dir)] == list(range(128, 1281, 128))
    assert torch.load(run_dir / "final.pt", weights_only=True)["live_steps"] == 1280


def test_resume_of_a_run_killed_before_its_first_checkpoint_starts_it_over(tmp_path):
    run_dir = tmp_path / "early"
    config = resolve_config("ppo", "arena", "goal", 0, total_steps=128, num_envs=2,
                            sets=["ppo.n_steps=64", "ppo.epochs=1"])
    run_dir.mkdir()
    (run_dir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))  # all a kill may leave
    result = _train("--resume", str(run_dir), "--no-progress")
    assert result.returncode == 0, result.stderr
    assert [int(r["live_steps"]) for r in _rows(run_dir)] == [128]
    assert (run_dir / "final.pt").exists()


def test_resume_with_more_steps_trains_the_run_longer(tmp_path):
    run_dir = tmp_path / "longer"
    result = _train(*TINY, "--agent", "ppo", "--steps", "128", "--run-dir", str(run_dir))
    assert result.returncode == 0, result.stderr
    result = _train("--resume", str(run_dir), "--steps", "256", "--no-progress")
    assert result.returncode == 0, result.stderr
    assert "budget 128 -> 256" in result.stderr
    assert [int(r["live_steps"]) for r in _rows(run_dir)] == [128, 256]
    assert yaml.safe_load((run_dir / "config.yaml").read_text())["total_steps"] == 256
    assert torch.load(run_dir / "final.pt", weights_only=True)["live_steps"] == 256
    first = torch.load(run_dir / "checkpoints" / "step_000000128.pt", weights_only=True)
    assert first["live_steps"] == 128  # the old budget's final model is still there


def _rewrite_run(run_dir: Path, change_config, change_state=None) -> None:
    """Edit a run's config.yaml and latest.pt as an older version would have written them."""
    config = yaml.safe_load((run_dir / "config.yaml").read_text())
    change_config(config)
    (run_dir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    latest = run_dir / "checkpoints" / "latest.pt"
    state = torch.load(latest, weights_only=True)
    change_config(state["config"])
    if change_state is not None:
        change_state(state["ppo"])
    torch.save(state, latest)


def test_a_run_from_before_replay_draw_resumes_with_the_episode_draw(tmp_path):
    """Run directories written before replay.draw existed hold no draw nor ties, in config.yaml nor
    in the checkpoint, whose REPLAY state is the buffer alone: they resume, with the episode draw
    and the newest-wins ties they were trained with."""
    run_dir = tmp_path / "old"
    result = _train(*TINY, "--agent", "sipp_replay", "--steps", "128", "--run-dir", str(run_dir))
    assert result.returncode == 0, result.stderr

    def drop_fields(config):
        for key in ("draw", "ties"):
            del config["agent"]["replay"][key]

    def old_state(ppo_state):
        buffer = ppo_state.pop("replay")["buffer"]
        del buffer["ties"]
        for episode in buffer["episodes"]:
            del episode["stored_at"]
        ppo_state["buffer"] = buffer

    _rewrite_run(run_dir, drop_fields, old_state)
    result = _train("--resume", str(run_dir), "--steps", "256", "--no-progress")
    assert result.returncode == 0, result.stderr
    assert [int(r["live_steps"]) for r in _rows(run_dir)] == [128, 256]
    assert "draw" not in yaml.safe_load((run_dir / "config.yaml").read_text())["agent"]["replay"]
    state = torch.load(run_dir / "checkpoints" / "latest.pt", weights_only=True)
    assert state["ppo"]["replay"]["buffer"]["ties"] == "newest"


def test_a_run_from_before_sil_resumes_without_it(tmp_path):
    """A run directory written before the sil section existed (config.yaml and the checkpoint's
    config without it) resumes as the run without SIL it was."""
    run_dir = tmp_path / "old"
    result = _train(*TINY, "--agent", "ppo", "--steps", "128", "--run-dir", str(run_dir))
    assert result.returncode == 0, result.stderr
    _rewrite_run(run_dir, lambda config: config["agent"].pop("sil"))
    result = _train("--resume", str(run_dir), "--steps", "256", "--no-progress")
    assert result.returncode == 0, result.stderr
    assert [int(r["live_steps"]) for r in _rows(run_dir)] == [128, 256]
    assert "sil_buffer_steps" not in _rows(run_dir)[0]


def test_sil_ppo_logs_its_buffer_and_updates_and_resumes_with_its_buffer(tmp_path):
    """SIL's columns in metrics.csv, its buffer in the checkpoint (weights_only) and back after a resume.
    Every 20-step episode is stored (sil.reward_threshold=-1), so 3 a slot fill 120 steps > 100 in the
    first rollout and its SIL updates run."""
    run_dir = tmp_path / "sil"
    sil = ["--set", "env.max_steps=20", "--set", "sil.reward_threshold=-1", "--set", "sil.batch_size=32",
           "--set", "sil.updates=2"]
    result = _train(*TINY, *sil, "--agent", "sil_ppo", "--steps", "128", "--run-dir", str(run_dir))
    assert result.returncode == 0, result.stderr
    (row,) = _rows(run_dir)
    assert set(SIL_COLUMNS) <= set(row)
    assert (int(row["sil_buffer_steps"]), int(row["sil_buffer_episodes"]), int(row["sil_updates"])) == (120, 6, 2)
    assert 0.0 <= float(row["sil_positive_share"]) <= 1.0 and float(row["sil_value_loss"]) >= 0.0
    state = torch.load(run_dir / "checkpoints" / "latest.pt", weights_only=True)
    assert sum(len(e["actions"]) for e in state["ppo"]["sil"]["buffer"]["episodes"]) == 120
    result = _train("--resume", str(run_dir), "--steps", "256", "--no-progress")
    assert result.returncode == 0, result.stderr
    assert [int(r["sil_buffer_steps"]) for r in _rows(run_dir)] == [120, 240]  # the stored 120 came back


def test_a_run_of_the_removed_segment_draw_is_refused_in_one_line(tmp_path):
    run_dir = tmp_path / "segment"
    result = _train(*TINY, "--agent", "sipp_replay", "--steps", "128", "--run-dir", str(run_dir))
    assert result.returncode == 0, result.stderr

    def segment(config):
        config["agent"]["replay"]["draw"] = "segment"
        del config["agent"]["replay"]["ties"]

    _rewrite_run(run_dir, segment)
    before = (run_dir / "metrics.csv").read_text()
    result = _train("--resume", str(run_dir), "--steps", "256", "--no-progress")
    assert result.returncode == 2
    message = result.stderr.strip().splitlines()
    assert len(message) == 1 and "'segment' was removed" in message[0] and LAST_SEGMENT_COMMIT in message[0]
    assert (run_dir / "metrics.csv").read_text() == before


def test_resume_refuses_a_new_budget_when_the_learning_rate_anneals(tmp_path):
    run_dir = tmp_path / "annealed"
    config = resolve_config("ppo", "arena", "goal", 0, total_steps=128, num_envs=2, sets=["ppo.anneal_lr=true"])
    run_dir.mkdir()
    (run_dir / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    result = _train("--resume", str(run_dir), "--steps", "256", "--no-progress")
    assert result.returncode == 2 and "anneals its learning rate" in result.stderr
    assert yaml.safe_load((run_dir / "config.yaml").read_text())["total_steps"] == 128


# ----------------------------------------------------------------- presets and --set


def test_presets_name_every_field_once_with_a_comment():
    for name in ("ppo", "sipp_replay"):
        text = (presets_dir() / f"{name}.yaml").read_text()
        for line in text.splitlines():
            if line.strip() and not line.lstrip().startswith("#") and not line.rstrip().endswith(":"):
                assert "#" in line, f"{name}.yaml: no comment on {line!r}"
    assert {"ppo", "sipp_replay"} <= set(available_presets())


def test_sipp_replay_is_ppo_plus_replay():
    ppo = resolve_config("ppo", "arena", "goal_tunnel", 0)
    sipp = resolve_config("sipp_replay", "arena", "goal_tunnel", 0)
    assert ppo["agent"]["replay"]["enabled"] is False and sipp["agent"]["replay"]["enabled"] is True
    sipp["agent"]["replay"]["enabled"] = False
    sipp["agent"]["name"] = "ppo"
    assert sipp == ppo


def test_paper_values_and_task_overrides():
    config = resolve_config("sipp_replay", "arena", "goal_tunnel", 0)
    ppo, replay = config["agent"]["ppo"], config["agent"]["replay"]
    assert (ppo["gamma"], ppo["gae_lambda"], ppo["vf_coef"], ppo["ent_coef"], ppo["lr"]) == (0.99, 0.95, 0.1, 0.02, 1e-4)
    assert (ppo["epochs"], ppo["minibatches"], ppo["clip"], ppo["value_clip"]) == (4, 7, 0.15, 0.15)
    assert (replay["buffer_size"], replay["prob"], replay["threshold"]) == (10, 0.3, 0.0)
    assert config["env"]["max_steps"] == 1000 and config["env"]["frame_skip"] == 2
    assert config["env"]["decision_period"] == 3  # one agent step = 2 Animal-AI steps of 3 frames
    env = resolve_config("ppo", "arena", "goal", 0, sets=["env.frame_skip=1", "env.decision_period=1"])["env"]
    assert (env["frame_skip"], env["decision_period"]) == (1, 1)
    assert config["total_steps"] == 1_000_000  # the paper's Figure 9: goal-tunnel over 1M live steps
    assert resolve_config("sipp_replay", "arena", "goal", 0)["total_steps"] == 300_000  # its goal panel
    assert resolve_config("sipp_replay", "arena", "goal_occluded_tunnel", 0)["total_steps"] == 2_000_000


def test_set_overrides_and_errors():
    config = resolve_config("ppo", "arena", "goal", 3, sets=["ppo.lr=3e-4", "replay.prob=0.9", "env.max_steps=50",
                                                              "ppo.reward_clip=1", "total_steps=1000"])
    assert config["agent"]["ppo"]["lr"] == 3e-4 and config["agent"]["replay"]["prob"] == 0.9
    assert config["env"]["max_steps"] == 50 and config["total_steps"] == 1000 and config["seed"] == 3
    with pytest.raises(ConfigError, match="unknown key"):
        resolve_config("ppo", "arena", "goal", 0, sets=["ppo.learning_rate=1"])
    with pytest.raises(ConfigError, match="expected a value like"):
        resolve_config("ppo", "arena", "goal", 0, sets=["ppo.epochs=many"])
    with pytest.raises(ConfigError, match="KEY=VALUE"):
        resolve_config("ppo", "arena", "goal", 0, sets=["ppo.lr"])
    with pytest.raises(ConfigError, match="must be 'current' or 'zero'"):
        resolve_config("ppo", "arena", "goal", 0, sets=["replay.logp=one"])
    with pytest.raises(ConfigError, match="no agent preset named"):
        resolve_config("nonesuch", "arena", "goal", 0)


@pytest.mark.parametrize("prob", [1.0, 1.5, -0.1])
def test_replay_prob_must_leave_room_for_live_steps(prob):
    # epsilon = 1: once the buffer holds an episode every slot replays forever, live steps stop
    # and the step budget is never reached; the error names the field and says why
    with pytest.raises(ConfigError, match=r"replay\.prob must be in \[0, 1\).*replayed steps are not live steps"):
        resolve_config("sipp_replay", "arena", "goal", 0, sets=[f"replay.prob={prob}"])
    assert resolve_config("sipp_replay", "arena", "goal", 0, sets=["replay.prob=0.99"])["agent"]["replay"]["prob"] == 0.99


def test_a_misspelt_task_fails_before_writing_anything(tmp_path):
    result = _train("--task", "goall", "--run-dir", str(tmp_path / "bad"), "--no-progress")
    assert result.returncode == 2 and "no arena file or task named 'goall'" in result.stderr
    assert not (tmp_path / "bad").exists()
