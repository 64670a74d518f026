"""The agent moves as Animal-AI's TrainingAgent, pinned to numbers worked out from its constants.

Constants (Kinds-of-Intelligence-CFI/animal-ai-unity): Assets/Prefabs/AAI3Agent.prefab gives the
agent Rigidbody m_Mass 100, m_Drag 1.2 and TrainingAgent speed 30, quickStopRatio 0.9,
rotationSpeed 100; Assets/Scripts/TrainingAgent.cs MoveAgent adds speed x 100 x fixedDeltaTime
= 60 u/s^2 (ForceMode.Acceleration) while grounded, multiplies the velocity by 0.9 on the no-move
action and turns fixedDeltaTime x rotationSpeed = 2 degrees a frame; a frame is 0.02 s. PhysX (our
reading) steps each frame as v' = (v + a dt)(1 - drag dt), x' = x + v' dt. So, from rest:
v_N = V (1 - d^N) with d = 0.976 and V = 1.2 d / (1 - d) = 48.8 u/s, and
x_N = dt V (N - d (1 - d^N) / (1 - d)). Our frame spreads the same velocity change over four
damped substeps, so positions lead PhysX's by a constant 0.92%: the tolerance is 1.5%.
"""

import mujoco
import numpy as np
import pytest

from sipp_pomdp.arena.env import ArenaEnv

DT, D = 0.02, 1 - 1.2 * 0.02
V = 1.2 * D / (1 - D)  # 48.8 u/s: top speed


def physx_distance(n: int) -> float:
    return DT * V * (n - D * (1 - D ** n) / (1 - D))


def open_world(tmp_path, items="", agent=(2, 0, 20), rotation=90):
    """A world whose outer walls do not collide, so the agent can run 60 units on the floor plane."""
    text = ("!ArenaConfig\narenas:\n  0: !Arena\n    t: 0\n    items:\n    - !Item\n      name: Agent\n"
            f"      positions: [!Vector3 {{x: {agent[0]}, y: {agent[1]}, z: {agent[2]}}}]\n"
            f"      rotations: [{rotation}]\n" + items)
    path = tmp_path / "open.yaml"
    path.write_text(text)
    env = ArenaEnv(path)
    env.reset(seed=0)
    model = env.world.model
    for i in range(4):
        g = model.geom(f"outer_wall_{i}").id
        model.geom_contype[g] = model.geom_conaffinity[g] = 0
    for _ in range(10):  # settle onto the floor: the agent is grounded from its first contact
        env.world.step_frame(env.data, 0.0, 0.0)
    return env


def agent_xy(env) -> np.ndarray:
    return env.data.qpos[env.world.agent_qpos[:2]].copy()


@pytest.mark.parametrize("frames, expected", [(10, 1.2000), (30, 8.7400), (100, 61.406)])
def test_distance_holding_forward_from_rest(tmp_path, frames, expected):
    assert physx_distance(frames) == pytest.approx(expected, abs=1e-3)  # the hand-computed values
    env = open_world(tmp_path)
    start = agent_xy(env)
    for _ in range(frames):
        env.world.step_frame(env.data, 1.0, 0.0)
    assert np.linalg.norm(agent_xy(env) - start) == pytest.approx(expected, rel=0.015)
    assert np.linalg.norm(env.agent_velocity) == pytest.approx(V * (1 - D ** frames), rel=1e-3)


def test_coasting_on_no_move_from_top_speed(tmp_path):
    # No-move: v *= 0.9, then drag: 0.9 x 0.976 = 0.8784 a frame; the distance is
    # V dt r / (1 - r) = 48.8 x 0.02 x 0.8784 / 0.1216 = 7.050 units.
    r = 0.9 * D
    expected = V * DT * r / (1 - r)
    assert expected == pytest.approx(7.050, abs=1e-3)
    env = open_world(tmp_path)
    env.data.qvel[env.world.agent_velocity.start] = V  # along +x, the agent's heading
    start = agent_xy(env)
    env.world.step_frame(env.data, 0.0, 0.0)
    assert env.agent_velocity[0] == pytest.approx(V * r, rel=1e-3)
    for _ in range(200):
        env.world.step_frame(env.data, 0.0, 0.0)
    assert np.linalg.norm(agent_xy(env) - start) == pytest.approx(expected, rel=0.015)


def test_turning_is_two_degrees_a_frame_and_instant(tmp_path):
    env = open_world(tmp_path)
    before = env.agent_rotation
    env.world.step_frame(env.data, 0.0, -1.0)  # TURNS: -1 is right, clockwise
    assert (env.agent_rotation - before) % 360 == pytest.approx(2.0, abs=1e-9)
    before = env.agent_rotation
    env.step(1)  # turn right for one agent step: 6 frames
    assert (env.agent_rotation - before) % 360 == pytest.approx(12.0, abs=1e-9)
    before = env.agent_rotation
    env.step(0)  # no angular momentum: releasing the turn stops it at once
    assert env.agent_rotation == pytest.approx(before, abs=1e-9)


def test_no_push_in_the_air(tmp_path):
    env = open_world(tmp_path)
    env.data.qpos[env.world.agent_qpos[2]] = 5.0  # lift the agent 5 above the floor
    mujoco.mj_forward(env.world.model, env.data)
    for _ in range(5):
        env.world.step_frame(env.data, 1.0, 0.0)
    assert abs(env.agent_velocity[0]) < 1e-6  # forward does nothing while not grounded
    assert env.agent_velocity[1] < -0.5  # it falls


def test_time_to_push_a_light_block_two_units(tmp_path):
    # Agent (100) against a LightBlock (220) it touches, from rest: M dv/dt = F - mu m_b g - c v with
    # F = 100 x 60 = 6000 N, c = 100 x 1.2147 = 121.5 (the per-frame drag 0.976 as a rate; the block
    # has m_Drag 0) and mu = 0.4, our block-floor friction (Animal-AI's block physic material is not
    # read). v_inf = 42.29, tau = 320 / 121.5 = 2.635 s; x(t) = v_inf (t - tau (1 - e^(-t/tau))) = 2
    # at t = 0.515 s = 25.8 frames. The contact is soft, so 20%.
    block = ("    - !Item\n      name: LightBlock\n      positions: [!Vector3 {x: 4.5, y: 0, z: 20}]\n"
             "      rotations: [0]\n      sizes: [!Vector3 {x: 4, y: 1, z: 2}]\n")
    env = open_world(tmp_path, block, agent=(2, 0, 20))
    k = next(i for i, o in enumerate(env.world.objects) if o.type == "LightBlock")
    body = env.world.model.body(f"LightBlock_{k}").id
    start = env.data.xpos[body].copy()
    frames = 0
    while np.linalg.norm(env.data.xpos[body] - start) < 2.0 and frames < 200:
        env.world.step_frame(env.data, 1.0, 0.0)
        frames += 1
    assert frames * DT == pytest.approx(0.515, rel=0.2)


def test_an_agent_step_is_frame_skip_decisions_of_decision_period_frames(tmp_path):
    env = open_world(tmp_path)
    t0 = env.data.time
    env.step(0)
    assert env.data.time - t0 == pytest.approx(0.12)  # 2 x 3 frames of 0.02 s
    env = ArenaEnv(env.config, decision_period=1, frame_skip=2)  # "frame-skip 2" as 2 physics frames
    env.reset(seed=0)
    t0 = env.data.time
    env.step(0)
    assert env.data.time - t0 == pytest.approx(0.04)
    with pytest.raises(ValueError, match="decision_period"):
        ArenaEnv(env.config, decision_period=0)

