"""The arena env: Gymnasium contract, determinism, camera conventions, object behaviour."""

import warnings

import gymnasium
import numpy as np
import pytest
from gymnasium.utils.env_checker import check_env

import sipp_pomdp  # noqa: F401 - registers the ids
from sipp_pomdp.arena.config import parse_arena_config
from sipp_pomdp.arena.env import ArenaEnv, is_dark
from sipp_pomdp.envs import TASKS, make_env, make_vector_env
from sipp_pomdp.registration import ARENA_ID

FORWARD = 3


def goal_mask(frame):
    """Pixels of the good goal's pastel green (189, 225, 139), and nothing else in the arenas.

    Sand and fences have red >= green, the sky and the light-blue walls blue > green.
    """
    f = frame.astype(int)
    return (f[..., 1] > 100) & (f[..., 1] > 1.1 * f[..., 0]) & (f[..., 1] > 1.3 * f[..., 2])


def arena(text_items, **arena_fields):
    fields = "".join(f"    {k}: {v}\n" for k, v in arena_fields.items())
    return parse_arena_config(f"!ArenaConfig\narenas:\n  0: !Arena\n{fields}    items:\n{text_items}", "test.yaml")


AGENT_AT = "    - !Item\n      name: Agent\n      positions: [!Vector3 {{x: {x}, y: 0, z: {z}}}]\n      rotations: [{r}]\n"


def item(name, x, z, size=(1, 1, 1), y=0, rot=0):
    return (f"    - !Item\n      name: {name}\n      positions: [!Vector3 {{x: {x}, y: {y}, z: {z}}}]\n"
            f"      rotations: [{rot}]\n      sizes: [!Vector3 {{x: {size[0]}, y: {size[1]}, z: {size[2]}}}]\n")


def body_of(env, type_name):
    k = next(i for i, o in enumerate(env.world.objects) if o.type == type_name)
    return env.world.model.body(f"{type_name}_{k}").id


def test_every_shared_animalai_file_builds_and_steps(animalai_configs):
    for path in sorted(animalai_configs.glob("*.yaml")):
        with warnings.catch_warnings():
            warnings.simplefilter("ignore")
            env = ArenaEnv(path, lenient=True)
        obs, info = env.reset(seed=1)
        for t in range(20):
            obs, reward, terminated, truncated, info = env.step(env.action_space.sample())
            if terminated or truncated:
                obs, info = env.reset()
        assert obs.shape == (84, 84, 3) and obs.dtype == np.uint8 and obs.std() > 1, path.name
        env.close()


def test_03_23_01_goal_is_straight_ahead(animalai_configs):
    """Rotation 90 faces +x: the goal at (35, 0, 20) is dead centre from (5, 0, 20)."""
    env = ArenaEnv(animalai_configs / "03-23-01.yaml")
    env.reset(seed=0)
    assert abs(env.agent_rotation - 90) < 1e-6
    # The boxes in the corridor hide the goal itself, so also render the same arena without them.
    text = (animalai_configs / "03-23-01.yaml").read_text()
    no_boxes = text.replace("name: Cardbox1", "name: Cardbox1\n      positions: []") \
        .split("    - !Item\n      name: Cardbox1")[0] + "    - !Item\n      name: GoodGoal" + \
        text.split("name: GoodGoal")[1]
    env2 = ArenaEnv(parse_arena_config(no_boxes, "03-23-01-no-boxes.yaml"))
    env2.reset(seed=0)
    # 30 units off through Animal-AI's 100-degree camera the goal is about one pixel wide at 84 x 84,
    # so look at a larger render of the same view.
    mask = goal_mask(env2.render_first_person(336))
    assert mask.sum() >= 2, "the goal is not in view"
    cols = np.nonzero(mask)[1]
    assert abs(cols.mean() - 167.5) < 8.0, f"goal centred at column {cols.mean():.1f}, expected the middle"


def test_same_seed_same_frames():
    runs = []
    for _ in range(2):
        env = ArenaEnv(sipp_pomdp.envs.resolve_arena("goal_occluded_tunnel"))
        frames = [env.reset(seed=123)[0]]
        rng = np.random.default_rng(0)
        for _ in range(30):
            frames.append(env.step(int(rng.integers(9)))[0])
        runs.append(np.stack(frames))
        env.close()
    np.testing.assert_array_equal(runs[0], runs[1])
    assert not np.array_equal(runs[0][0], runs[0][-1])  # the view changes as the agent moves


@pytest.mark.parametrize("env_id", sorted(TASKS.values()) + [ARENA_ID])
def test_check_env_passes_for_every_registered_id(env_id):
    kwargs = {"arena": "goal_tunnel"} if env_id == ARENA_ID else {}
    env = gymnasium.make(env_id, **kwargs)
    check_env(env.unwrapped, skip_render_check=True)
    env.close()


def test_renderer_is_kept_across_resets_and_steps_do_not_leak():
    import resource

    env = ArenaEnv(sipp_pomdp.envs.resolve_arena("goal_behind_wall"))
    env.reset(seed=0)
    env.action_space.seed(0)

    def random_steps(n):
        # A random walk can reach the (randomly placed) goal: an ended episode restarts.
        for _ in range(n):
            _, _, terminated, truncated, _ = env.step(env.action_space.sample())
            if terminated or truncated:
                env.reset()

    random_steps(300)
    base = resource.getrusage(resource.RUSAGE_SELF).ru_maxrss
    for episode in range(30):
        env.reset()
        random_steps(100)
    grown_mb = (resource.getrusage(resource.RUSAGE_SELF).ru_maxrss - base) / 1024
    assert env._renderer.contexts_built == 1  # same meshes and textures: no new MjrContext
    assert grown_mb < 20, f"resident memory grew {grown_mb:.1f} MB over 3000 steps and 30 resets"


def test_info_and_views():
    env = ArenaEnv(sipp_pomdp.envs.resolve_arena("goal"), render_mode="rgb_array", render_view="overhead")
    obs, info = env.reset(seed=0)
    for key in ("success", "agent_pos", "goal_pos", "passed", "arena_index", "score"):
        assert key in info
    top = env.render()
    assert top.shape == (256, 256, 3)
    col, row = env.overhead_pixel(info["goal_pos"], 256)
    patch = top[max(row - 3, 0):row + 4, max(col - 3, 0):col + 4]
    assert goal_mask(patch).any(), "the goal is not where overhead_pixel says"
    assert env.render_first_person(128).shape == (128, 128, 3)


def test_info_goal_pos_is_the_nearest_good_goal_not_yet_eaten():
    # two good goals (GoodGoalMulti: the first eaten does not end the episode), a bad one nearest
    items = (AGENT_AT.format(x=20, z=10, r=0) + item("BadGoal", 20, 12) + item("GoodGoalMulti", 20, 14)
             + item("GoodGoalMulti", 30, 30))
    env = ArenaEnv(arena(items))
    _, info = env.reset(seed=0)
    assert info["goal_pos"][[0, 2]] == pytest.approx([20, 14], abs=0.1)
    env._eaten[1] = True  # the near good goal eaten: the far one is next
    assert env._info(done=False)["goal_pos"][[0, 2]] == pytest.approx([30, 30], abs=0.1)
    env._eaten[2] = True
    assert np.isnan(env._info(done=False)["goal_pos"]).all()
    env.close()


def test_light_box_is_pushed_faster_than_heavy_box():
    # Animal-AI's masses (agent 100, LightBlock 220, HeavyBlock 420) against the agent's 60 u/s^2
    # push: both yield; over 5 steps (0.6 s) the light block goes about 2.6 units, the heavy about 1.5.
    moved = {}
    for name in ("LightBlock", "HeavyBlock"):
        env = ArenaEnv(arena(AGENT_AT.format(x=20, z=10, r=0) + item(name, 20, 12.5, size=(2, 1, 4))))
        env.reset(seed=0)
        start = env.data.xpos[body_of(env, name)].copy()
        for _ in range(5):
            env.step(FORWARD)
        moved[name] = np.linalg.norm(env.data.xpos[body_of(env, name)] - start)
        env.close()
    assert moved["LightBlock"] > 1.5, moved
    assert 0.2 * moved["LightBlock"] < moved["HeavyBlock"] < 0.8 * moved["LightBlock"], moved


def test_vector_env_stacks_four_frames():
    venv = make_vector_env("goal", num_envs=2, vectorization="sync")
    obs, info = venv.reset(seed=0)
    assert obs.shape == (2, 4, 84, 84, 3) and obs.dtype == np.uint8
    np.testing.assert_array_equal(obs[:, 0], obs[:, 3])  # padded with the reset frame
    obs2, *_ = venv.step(np.array([FORWARD, FORWARD]))
    np.testing.assert_array_equal(obs2[:, 2], obs[:, 3])
    venv.close()


def test_make_env_by_task_and_by_path(tmp_path):
    env = make_env("goal")
    assert env.observation_space.shape == (84, 84, 3)
    env.close()
    with pytest.raises(FileNotFoundError, match="tasks: goal"):
        make_env("no_such_task")


def test_blackout_frames_are_dark_and_the_light_returns():
    # Blackout values count Animal-AI steps: the light switches at frame value x decision period
    # (Lights.cs LightStatus: step == _nextFrameSwitch * agentDecisionInterval).
    assert [is_dark(f, (4, 8), 1) for f in (3, 4, 7, 8)] == [False, True, True, False]
    assert [is_dark(f, (-4,), 1) for f in (3, 4, 7, 8)] == [False, True, True, False]
    assert [is_dark(f, (25, 30), 3) for f in (74, 75, 89, 90)] == [False, True, True, False]
    assert [is_dark(f, (-20,), 3) for f in (59, 60, 119, 120, 180)] == [False, True, True, False, True]
    # Agent steps of 6 frames: [25, 30] is dark from frame 75 to 90, after agent steps 13 and 14 (78, 84).
    env = ArenaEnv(arena(AGENT_AT.format(x=20, z=10, r=0) + item("GoodGoal", 20, 20), blackouts="[25, 30]"))
    obs, _ = env.reset(seed=0)
    frames = [obs] + [env.step(0)[0] for _ in range(16)]  # frames 0, 6, ..., 96
    assert [k for k, f in enumerate(frames) if f.max() == 0] == [13, 14]
    env = ArenaEnv(arena(AGENT_AT.format(x=20, z=10, r=0) + item("GoodGoal", 20, 20), blackouts="[-20]"))
    obs, _ = env.reset(seed=0)
    frames = [obs] + [env.step(0)[0] for _ in range(40)]  # dark over frames 60-119 and 180-239
    assert [k for k, f in enumerate(frames) if f.max() == 0] == list(range(10, 20)) + list(range(30, 40))


def test_animalai_reward_and_pass_mark():
    items = AGENT_AT.format(x=20, z=10, r=0) + item("GoodGoal", 20, 14, size=(2, 2, 2))
    env = ArenaEnv(arena(items, t=100, pass_mark=1.5), reward="animalai")
    env.reset(seed=0)
    total, steps = 0.0, 0
    while True:
        _, r, term, trunc, info = env.step(FORWARD)
        total, steps = total + r, steps + 1
        if term or trunc:
            break
    assert term and info["success"]
    assert total == pytest.approx(2.0 - steps / 100)  # +size of the goal, -1/t per step
    assert info["passed"] is True


def test_bad_goal_and_death_zone_end_the_episode():
    for name, size in (("BadGoal", (1, 1, 1)), ("DeathZone", (6, 0, 6))):
        env = ArenaEnv(arena(AGENT_AT.format(x=20, z=10, r=0) + item(name, 20, 15, size=size)), reward="animalai")
        env.reset(seed=0)
        for _ in range(60):
            _, r, term, trunc, info = env.step(FORWARD)
            if term:
                break
        assert term and not info["success"] and info["score"] < 0, name


def test_bouncing_goal_moves_and_bounces_off_walls():
    items = AGENT_AT.format(x=5, z=5, r=0) + item("GoodGoalBounce", 20, 32, rot=0)
    env = ArenaEnv(arena(items))
    env.reset(seed=0)
    body = body_of(env, "GoodGoalBounce")
    zs = []
    for _ in range(90):
        env.step(0)
        zs.append(env.data.xpos[body][1])  # MuJoCo y = arena z
    assert max(zs) > 35  # it rolled toward +z (its facing direction) ...
    assert zs[-1] < max(zs) - 3  # ... and came back off the outer wall


@pytest.mark.parametrize("name", ["UBlock", "LBlock", "JBlock", "HollowBox"])
def test_shaped_blocks_build_and_can_be_pushed(name):
    size = (2, 1, 2) if name == "HollowBox" else (3, 1, 3)
    env = ArenaEnv(arena(AGENT_AT.format(x=20, z=10, r=0) + item(name, 20, 14, size=size)))
    env.reset(seed=0)
    body = body_of(env, name)
    start = env.data.xpos[body].copy()
    for _ in range(40):
        env.step(FORWARD)
    assert np.linalg.norm(env.data.xpos[body] - start) > 1.0


def test_several_arenas_cycle_in_order_and_info_says_which():
    text = "!ArenaConfig\narenas:\n" + "".join(
        f"  {i}: !Arena\n    items:\n" + AGENT_AT.format(x=5 + i, z=5, r=0) for i in range(3))
    env = ArenaEnv(parse_arena_config(text, "three.yaml"))
    seen = [env.reset(seed=0)[1]["arena_index"]] + [env.reset()[1]["arena_index"] for _ in range(4)]
    assert seen == [0, 1, 2, 0, 1]
    _, info = env.reset(options={"arena_index": 2})
    assert info["arena_index"] == 2 and info["agent_pos"][0] == pytest.approx(7)


def test_hot_zone_costs_a_little_each_step_inside():
    items = AGENT_AT.format(x=20, z=20, r=0) + item("HotZone", 20, 20, size=(6, 0, 6))
    env = ArenaEnv(arena(items, t=100), reward="animalai")
    env.reset(seed=0)
    _, r_in, *_ = env.step(0)
    assert r_in < -1.0 / 100  # the step cost and the zone's


def fence_mask(frame):
    """Pixels of the near-white outer fences (lit: grey-white, no tint)."""
    f = frame.astype(int)
    return (f.min(-1) > 130) & (f.max(-1) - f.min(-1) < 20)


def face_the_goal(env) -> bool:
    """Put the agent where its eye sees the first good goal's centre unblocked; False if nowhere.

    Tries 16 headings around the goal at 4-12 units, on the floor, without overlapping
    anything: independent of the task file's layout, the dynamics and the camera.
    """
    import math

    import mujoco

    m, d, w = env.world.model, env.data, env.world
    goal = next(g for g in w.goals if g.reward > 0)
    goal_geom = int(m.body_geomadr[goal.body])
    centre = d.xpos[goal.body].copy()
    start = m.body_pos[w.agent_body]
    groups = np.ones(6, dtype=np.uint8)
    groups[3] = 0  # not the agent's own ball
    for dist in (4.0, 6.0, 8.0, 10.0, 12.0):
        for k in range(16):
            a = 2 * math.pi * k / 16
            x, y = centre[0] + dist * math.cos(a), centre[1] + dist * math.sin(a)
            if not (1 < x < 39 and 1 < y < 39):
                continue
            d.qpos[w.agent_qpos[:3]] = [x - start[0], y - start[1], 0.0]
            d.qpos[w.agent_qpos[3]] = math.atan2(centre[1] - y, centre[0] - x)
            d.qvel[:] = 0
            mujoco.mj_forward(m, d)
            agent_geoms = {g for g in range(m.ngeom) if m.geom_bodyid[g] == w.agent_body}
            if any(d.contact[c].dist < -0.01 and {d.contact[c].geom1, d.contact[c].geom2} & agent_geoms
                   and m.geom_type[d.contact[c].geom1] != mujoco.mjtGeom.mjGEOM_PLANE
                   and m.geom_type[d.contact[c].geom2] != mujoco.mjtGeom.mjGEOM_PLANE for c in range(d.ncon)):
                continue
            eye = d.cam_xpos[w.eye_camera].copy()
            hit = np.array([-1], dtype=np.int32)
            mujoco.mj_ray(m, d, eye, centre - eye, groups, 1, -1, hit)
            if hit[0] == goal_geom:
                return True
    return False


@pytest.mark.parametrize("task", list(TASKS))
def test_fast_and_high_quality_both_show_the_goal_and_the_walls(task):
    """The rendering fast path must never hide what the task needs.

    At reset the fences frame the scene; from a spot with a clear line of sight the goal
    shows in its own pastel green, in both qualities.
    """
    frames = {}
    for quality in ("fast", "high"):
        env = ArenaEnv(sipp_pomdp.envs.resolve_arena(task), quality=quality)
        obs, _ = env.reset(seed=0, options={"arena_index": 0})
        assert fence_mask(obs).mean() > 0.03, f"fences not visible at reset with quality={quality}"
        assert face_the_goal(env), "no spot found that sees the goal"
        frames[quality] = env.render_first_person(84)
        env.close()
    for quality, frame in frames.items():
        assert goal_mask(frame).sum() >= 4, f"goal not visible with quality={quality}"
    assert not np.array_equal(frames["fast"], frames["high"])  # the settings do differ


@pytest.mark.parametrize("how", ["close", "garbage-collect"])
def test_closing_one_env_does_not_blank_another(how):
    """GL names are per context: freeing one env's renderer must not touch another's."""
    a = ArenaEnv(sipp_pomdp.envs.resolve_arena("goal"))
    b = ArenaEnv(sipp_pomdp.envs.resolve_arena("goal"))
    a.reset(seed=0)
    first, _ = b.reset(seed=0)
    if how == "close":
        a.close()
    del a
    import gc

    gc.collect()
    frames = [b.step(2)[0] for _ in range(5)]  # turning left: every frame differs
    assert all(not np.array_equal(f, g) for f, g in zip([first] + frames, frames))
    fresh = ArenaEnv(sipp_pomdp.envs.resolve_arena("goal"))
    fresh.reset(seed=0)
    for _ in range(5):
        expected = fresh.step(2)[0]
    np.testing.assert_array_equal(frames[-1], expected)


@pytest.mark.parametrize("quality", ["fast", "high"])
@pytest.mark.parametrize("goal", ["GoodGoal", "BadGoal", "GoodGoalMulti"])
def test_goals_show_animalai_colours_unlit(goal, quality):
    """Goals are flat and unlit in Animal-AI's on-screen pastels (sipp_pomdp/arena/look.py cites them).

    A large goal straight ahead fills the frame's centre; every pixel there is within 8/255
    of the target, whatever the lights and shadows do.
    """
    from sipp_pomdp.arena.look import GOAL_SCREEN_RGB

    # 2.5 ahead of Animal-AI's eye (at the ball's centre, 100 degrees wide) the goal fills the centre
    env = ArenaEnv(arena(AGENT_AT.format(x=20, z=16, r=0) + item(goal, 20, 18.5, size=(3, 3, 3))), quality=quality)
    obs, _ = env.reset(seed=0)
    env.close()
    centre = obs[37:48, 37:48].reshape(-1, 3).astype(int)
    assert np.abs(centre - np.array(GOAL_SCREEN_RGB[goal])).max() <= 8, centre.min(0).tolist() + centre.max(0).tolist()
