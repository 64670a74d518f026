"""`sipp-pomdp evaluate`: fixed seeds disjoint from training, the same number
for the same seeds, a Wilson interval, pass/fail per arena, how near each
episode came to its goal."""

import json
import subprocess
import sys

import numpy as np
import pytest
import torch

from sipp_pomdp.agent import checkpoint, load_policy
from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.run.config import resolve_config
from sipp_pomdp.run.envs import EVAL_SEED_BASE, evaluation_seeds, training_seeds
from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.scripted import WaypointController, task_route
from sipp_pomdp.envs import resolve_arena
from sipp_pomdp.run.approach import Approach
from sipp_pomdp.run.evaluate import RandomPolicy, evaluate, format_result, summarize, wilson_interval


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


def _approach_along(env, route, max_steps=1000) -> tuple[Approach, dict]:
    controller = WaypointController(route)
    _, info = env.reset(seed=0)
    approach = Approach(info)
    for _ in range(max_steps):
        _, _, terminated, truncated, info = env.step(controller.act(env))
        approach.update(info)
        if terminated or truncated:
            break
    return approach, info


def test_approach_tells_a_climb_onto_the_wall_from_the_floor_and_the_goal_reached():
    env = ArenaEnv(resolve_arena("goal_on_wall"))
    env.reset(seed=0)
    start = float(np.linalg.norm(env.agent_position - env.goal_positions()[0]))
    route = task_route("goal_on_wall", env)
    try:
        floor, info = _approach_along(env, route[:1], max_steps=60)  # the first leg, on the floor
        assert not info["success"]
        assert floor.result()["highest"] < 0.05 and floor.result()["goal_height"] == pytest.approx(2.0)
        up_and_off, info = _approach_along(env, route[:-2] + [(20, 22), (14, 22)], max_steps=400)
        assert not info["success"] and info["agent_pos"][1] < 0.05  # it fell off the wall again
        assert up_and_off.result()["highest"] > 1.9  # but it had climbed to the goal's height
        solved, info = _approach_along(env, route)
        assert info["success"]
        assert solved.result()["closest_to_goal"] < 1.5 < start  # goal and agent are each about 1 across
    finally:
        env.close()


def test_evaluate_reports_how_near_and_whether_a_raised_goals_height_was_reached(untrained_checkpoint):
    config = resolve_config("ppo", "arena", "goal_on_wall", 0, sets=["env.max_steps=15"])
    result = evaluate(RandomPolicy(), config["env"], episodes=3, num_envs=3)
    for e in result["episodes"]:
        assert e["goal_height"] == pytest.approx(2.0) and e["highest"] < 0.05 and e["closest_to_goal"] > 2.0
    s = result["summary"]
    assert s["reached_goal_height"] == 0.0 and s["reached_goal_height_ci95"][0] == pytest.approx(0.0, abs=1e-12)
    assert s["closest_to_goal_median"] == pytest.approx(np.median([e["closest_to_goal"] for e in result["episodes"]]))
    assert "reached the raised goal's height in 0.000 of episodes" in format_result(result, "random")
    # On the flat goal task nothing is raised: the closest approach, no height to reach.
    policy, config = load_policy(untrained_checkpoint)
    flat = evaluate(policy, config["env"], episodes=2, num_envs=2)["summary"]
    assert flat["closest_to_goal_median"] > 0 and "reached_goal_height" not in flat
