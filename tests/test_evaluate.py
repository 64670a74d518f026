"""`sipp-pomdp evaluate`: fixed seeds disjoint from training, the same number
for the same seeds, a Wilson interval, pass/fail per arena."""

import json
import subprocess
import sys

import pytest
import torch

from sipp_pomdp.agent import checkpoint, load_policy
from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.run.envs import EVAL_SEED_BASE, evaluation_seeds, training_seeds
from sipp_pomdp.run.evaluate import evaluate, summarize, wilson_interval


@pytest.fixture(scope="module")
def untrained_checkpoint(tmp_path_factory):
    """A checkpoint of a fresh network for goal, episodes cut at 12 steps (to be quick)."""
    torch.manual_seed(0)
    config = resolve_config("ppo", "arena", "goal", 0, sets=["env.max_steps=12"])
    model = ActorCritic((4, 84, 84, 3), 9)
    path = tmp_path_factory.mktemp("ckpt") / "model.pt"
    checkpoint.save({"format": checkpoint.FORMAT, "kind": "model", "config": config, "obs_shape": [4, 84, 84, 3],
                     "num_actions": 9, "intrinsic_value": False, "live_steps": 0, "model": model.state_dict()}, path)
    return path


def test_wilson_interval_known_values():
    assert wilson_interval(5, 10) == pytest.approx((0.2366, 0.7634), abs=1e-4)
    assert wilson_interval(0, 10) == pytest.approx((0.0, 0.2775), abs=1e-4)
    assert wilson_interval(10, 10) == pytest.approx((0.7225, 1.0), abs=1e-4)
    assert wilson_interval(81, 100) == pytest.approx((0.7222, 0.8749), abs=1e-4)


def test_evaluation_seeds_are_disjoint_from_training_seeds():
    train = {s for seed in range(20) for restart in range(5) for s in training_seeds(seed, 16, restart)}
    assert max(train) < EVAL_SEED_BASE <= min(evaluation_seeds(1000))
    assert evaluation_seeds(3) == [EVAL_SEED_BASE, EVAL_SEED_BASE + 1, EVAL_SEED_BASE + 2]


def test_same_seeds_give_the_same_result_whatever_the_number_of_envs(untrained_checkpoint):
    policy, config = load_policy(untrained_checkpoint)
    a = evaluate(policy, config["env"], episodes=5, num_envs=2)
    b = evaluate(policy, config["env"], episodes=5, num_envs=3)
    assert a == b
    assert [e["seed"] for e in a["episodes"]] == evaluation_seeds(5)
    assert all(e["length"] <= 12 for e in a["episodes"])
    s = a["summary"]
    assert 0.0 <= s["success_ci95"][0] <= s["success_rate"] <= s["success_ci95"][1] <= 1.0


def test_cli_prints_success_rate_and_writes_json(untrained_checkpoint, tmp_path):
    out = tmp_path / "eval.json"
    result = subprocess.run([sys.executable, "-m", "sipp_pomdp", "evaluate", str(untrained_checkpoint),
                             "--episodes", "3", "--num-envs", "3", "--output", str(out)],
                            capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stderr
    assert "success rate" in result.stdout and "95% Wilson CI" in result.stdout
    data = json.loads(out.read_text())
    assert data["summary"]["episodes"] == 3 and len(data["episodes"]) == 3


def test_cli_rejects_a_missing_run(tmp_path):
    result = subprocess.run([sys.executable, "-m", "sipp_pomdp", "evaluate", str(tmp_path / "nope")],
                            capture_output=True, text=True, timeout=120)
    assert result.returncode == 2 and "neither a checkpoint file nor a run directory" in result.stderr


def test_pass_fail_per_arena():
    episodes = [{"seed": EVAL_SEED_BASE + k, "return": 0.0, "length": 5, "success": k % 2 == 0,
                 "passed": k % 2 == 0 or k == 3, "arena_index": k % 2} for k in range(6)]
    s = summarize(episodes, {"name": "file.yaml"}, deterministic=False)["summary"]
    assert s["pass_by_arena"] == {"0": {"episodes": 3, "passed": 3, "pass_rate": 1.0},
                                  "1": {"episodes": 3, "passed": 1, "pass_rate": 1 / 3}}
    assert s["success_rate"] == 0.5


def test_random_atari_baseline_acts_over_the_games_minimal_action_set():
    """`evaluate random --atari GAME` is the baseline the Atari runs are judged against:
    uniform over the actions the agents choose from, and reproducible by seed."""
    import numpy as np

    from sipp_pomdp.run.evaluate import RandomPolicy, random_atari_policy

    assert random_atari_policy("Gravitar").num_actions == 18
    pong = random_atari_policy("Pong")
    assert pong.num_actions == 6
    acts = pong.act(np.zeros((200, 1)), rngs=[np.random.default_rng(k) for k in range(200)])
    assert set(acts.tolist()) == set(range(6))
    again = RandomPolicy(6).act(np.zeros((1, 1)), rngs=[np.random.default_rng(0)])
    assert again[0] == pong.act(np.zeros((1, 1)), rngs=[np.random.default_rng(0)])[0]


def test_cli_random_atari_rejects_an_unknown_game():
    out = subprocess.run([sys.executable, "-m", "sipp_pomdp", "evaluate", "random", "--atari", "NoSuchGame"],
                         capture_output=True, text=True)
    assert out.returncode == 2
    assert "unknown Atari game 'NoSuchGame'" in out.stderr
