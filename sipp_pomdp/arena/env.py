"""The arena as a Gymnasium environment: first-person 84x84 RGB, Discrete(9).

Time as Animal-AI's: a physics frame is 0.02 s; its Python side steps the game
in decisions of ``decision_period`` frames (3, AAI3EnvironmentManager.cs
defaultDecisionPeriod); an agent step repeats the action for ``frame_skip``
such decisions (2, the SIPP paper's frame-skip, read as a wrapper over
Animal-AI steps): 6 frames = 0.12 s. Only the last frame is rendered, and no
Python runs per physics substep.
Reward ``binary`` (the SIPP tasks): 1 for reaching a good goal, else 0.
Reward ``animalai``: Animal-AI's scoring (ARENAS.md). ``info`` always holds
``success``, ``agent_pos`` and ``goal_pos`` (in the arena file's coordinates:
x, y up, z), ``score`` (the Animal-AI score so far), ``arena_index`` and, at
the end of an episode whose arena sets a pass mark, ``passed``.

Misuse is refused with a clear error, not cast or carried on: an action must
be an integer in 0..8 (Python or NumPy integer, or a 0-d integer array; not a
float, bool or string); a seed an integer >= 0; ``step`` after the episode
ended needs a ``reset``; a closed env stays closed; ``render_size`` is at most
``MAX_RENDER_SIZE`` pixels. An env pickles at any time (its GL context is made
again where it is unpickled). An env is not thread-safe: its GL context belongs
to the thread that first reset it, and a call from any other thread raises.
"""

from __future__ import annotations

import math
import threading
from pathlib import Path

import gymnasium
import mujoco
import numpy as np
from gymnasium import spaces

from sipp_pomdp.arena.config import ArenaConfig, load_arena_config
from sipp_pomdp.arena.files import resolve_arena
from sipp_pomdp.arena.geometry import ARENA_SIZE
from sipp_pomdp.arena.layout import layout_arena
from sipp_pomdp.arena.renderer import ArenaRenderer
from sipp_pomdp.arena.world import AGENT_RADIUS, MAX_RENDER_SIZE, World, build_world, initial_yaw

# Discrete(9) = [none, forward, backward] x [none, right, left], flattened row-major.
MOVES = (0.0, 1.0, -1.0)
TURNS = (0.0, -1.0, 1.0)  # right = clockwise from above = negative yaw
DECISION_PERIOD = 3  # physics frames per Animal-AI step (AAI3EnvironmentManager.cs: defaultDecisionPeriod = 3)
FRAME_SKIP = 2  # Animal-AI steps per agent step (the SIPP paper's frame-skip 2)
REWARD_MODES = ("binary", "animalai")
QUALITIES = ("fast", "high")
EAT_MARGIN = 0.05
OVERHEAD_EXTENT = ARENA_SIZE + 1.0


def is_dark(frame: int, blackouts: tuple[int, ...], decision_period: int = DECISION_PERIOD) -> bool:
    """Animal-AI blackouts at physics ``frame``: listed values toggle the light; [-N] every N.

    Values count Animal-AI steps: Lights.cs LightsSwitch.LightStatus(step, agentDecisionInterval)
    switches when the frame count equals value x decision period.
    """
    if not blackouts:
        return False
    if blackouts[0] < 0:
        period = -blackouts[0] * decision_period
        return (frame // period) % 2 == 1
    return sum(1 for b in blackouts if b * decision_period <= frame) % 2 == 1


class ArenaEnv(gymnasium.Env):
    metadata = {"render_modes": ["rgb_array"], "render_fps": 25}

    def __init__(
        self,
        arena: str | Path | ArenaConfig,
        *,
        reward: str = "binary",
        frame_skip: int = FRAME_SKIP,
        decision_period: int = DECISION_PERIOD,
        max_steps: int | None = None,
        size: int = 84,
        quality: str = "fast",
        render_mode: str | None = None,
        render_view: str = "first_person",
        render_size: int = 256,
        arena_index: int | None = None,
        lenient: bool = False,
    ):
        if reward not in REWARD_MODES:
            raise ValueError(f"reward must be one of {REWARD_MODES}, got {reward!r}")
        if quality not in QUALITIES:
            raise ValueError(f"quality must be one of {QUALITIES}, got {quality!r}")
        if render_mode not in (None, "rgb_array"):
            raise ValueError(f"render_mode must be None or 'rgb_array', got {render_mode!r}")
        if render_view not in ("first_person", "overhead"):
            raise ValueError(f"render_view must be 'first_person' or 'overhead', got {render_view!r}")
        if frame_skip < 1 or decision_period < 1 or size < 8:
            raise ValueError("frame_skip and decision_period must be >= 1 and size >= 8")
        _check_size(size, "size")
        _check_size(render_size, "render_size")
        if isinstance(arena, ArenaConfig):
            self.config = arena
        else:
            self.config = load_arena_config(resolve_arena(arena), lenient=lenient)
        if arena_index is not None and not 0 <= arena_index < len(self.config.arenas):
            raise ValueError(f"arena_index {arena_index} out of range: the file has {len(self.config.arenas)} arenas")
        self.reward_mode = reward
        self.frame_skip = frame_skip
        self.decision_period = decision_period
        self.frames_per_step = frame_skip * decision_period
        self.max_steps = max_steps
        self.size = size
        self.quality = quality
        self.render_mode = render_mode
        self.render_view = render_view
        self.render_size = render_size
        self.fixed_arena_index = arena_index
        self.observation_space = spaces.Box(0, 255, (size, size, 3), dtype=np.uint8)
        self.action_space = spaces.Discrete(9)

        self._renderer = None  # made at the first reset, in the process that steps the env
        self._next_cycle = 0
        self.world: World | None = None
        self.data: mujoco.MjData | None = None
        self.arena_index = 0
        self._ended = False  # the episode terminated or was truncated: step() needs a reset()
        self._closed = False
        self._owner: int | None = None  # the thread whose GL context this env renders with

    # ------------------------------------------------------------------ misuse

    def _check_usable(self, call: str) -> None:
        """Refuse a closed env and a call from a thread other than the GL context's."""
        if self._closed:
            raise RuntimeError(f"{call}() on a closed ArenaEnv; make a new one")
        thread = threading.get_ident()
        if self._owner is None:
            self._owner = thread
        elif thread != self._owner:
            raise RuntimeError(f"{call}() from another thread: an ArenaEnv is not thread-safe (its GL context "
                               "belongs to the thread that first reset it); give each thread its own env")

    def _check_step(self, action) -> int:
        """The action as an int in 0..8 (Gymnasium's Discrete.contains, bools refused), or a clear error."""
        self._check_usable("step")
        if self.world is None:
            raise RuntimeError("call reset() before step()")
        if self._ended:
            raise RuntimeError("the episode has ended (terminated or truncated); call reset() before step()")
        if isinstance(action, np.ndarray):
            if action.shape != ():
                raise ValueError(f"action must be one integer in 0..8, got an array of shape {action.shape}")
            action = action[()]
        if isinstance(action, (bool, np.bool_)) or not isinstance(action, (int, np.integer)):
            shown = repr(action) if isinstance(action, (bool, np.bool_, float, np.floating)) else type(action).__name__
            raise TypeError(f"action must be an integer in 0..8, got {shown}")
        if not 0 <= action < 9:
            raise ValueError(f"action must be in 0..8, got {int(action)}")
        self._ensure_renderer()
        return int(action)

    def _check_reset(self, seed) -> int | None:
        """The seed as a Python int (Gymnasium refuses NumPy's), or a clear error."""
        self._check_usable("reset")
        if seed is not None and (isinstance(seed, (bool, np.bool_)) or not isinstance(seed, (int, np.integer))):
            raise TypeError(f"seed must be None or an integer >= 0, got {type(seed).__name__}")
        if seed is not None and seed < 0:
            raise ValueError(f"seed must be None or an integer >= 0, got {seed}")
        return None if seed is None else int(seed)

    def _ensure_renderer(self) -> None:
        """The GL context and assets, made again in a process this env was unpickled into."""
        if self._renderer is None and self.world is not None:
            model = self.world.model
            self._renderer = ArenaRenderer(model.vis.global_.offwidth, model.vis.global_.offheight,
                                           fast_textures=self.quality == "fast")
            self._renderer.set_model(model)

    @property
    def renderer(self):
        """The env's ``ArenaRenderer`` (its GL and MjrContext), made at the first reset; None before."""
        return self._renderer

    def __getstate__(self):
        state = dict(self.__dict__)
        state["_renderer"] = None  # GL lives in one process and thread; it is made again on first use
        state["_owner"] = None
        return state

    # ------------------------------------------------------------------ episode

    def _choose_arena(self, seeded: bool, options: dict | None) -> int:
        n = len(self.config.arenas)
        if options and "arena_index" in options:
            index = int(options["arena_index"])
            if not 0 <= index < n:
                raise ValueError(f"arena_index {index} out of range: the file has {n} arenas")
            return index
        if self.fixed_arena_index is not None:
            return self.fixed_arena_index
        if self.config.randomize_arenas:
            return int(self.np_random.integers(n))
        if seeded:  # a seeded reset starts the cycle again, so a seed fixes the episode
            self._next_cycle = 0
        index = self._next_cycle % n
        self._next_cycle += 1
        return index

    def reset(self, *, seed: int | None = None, options: dict | None = None):
        seed = self._check_reset(seed)
        super().reset(seed=seed)
        self.arena_index = self._choose_arena(seed is not None, options)
        arena = self.config.arenas[self.arena_index]
        agent, objects = layout_arena(arena, self.np_random)
        self.world = build_world(agent, objects, self.quality)
        model = self.world.model
        self.data = mujoco.MjData(model)
        self.data.qpos[self.world.agent_qpos[3]] = initial_yaw(agent)
        for adr, velocity in self.world.bounce:
            self.data.qvel[adr:adr + 3] = velocity
        mujoco.mj_forward(model, self.data)
        if self._renderer is None:
            self._ensure_renderer()  # made, and pointed at this model
        else:
            self._renderer.set_model(model)

        self._arena = arena
        self._time_limit = self.max_steps if self.max_steps is not None else arena.time_limit
        self._steps = 0
        self._frame = 0
        self._score = 0.0
        self._eaten = np.zeros(len(self.world.goals), dtype=bool)
        self._multi_left = sum(g.multi and g.reward > 0 for g in self.world.goals)
        self._success = False
        self._ended = False
        return self._observe(), self._info(done=False)

    def step(self, action):
        action = self._check_step(action)
        move, turn = MOVES[action // 3], TURNS[action % 3]
        world, data = self.world, self.data
        terminated = False
        score_before = self._score
        for _ in range(self.frames_per_step):
            world.step_frame(data, move, turn)
            self._frame += 1
            terminated = self._touch_goals_and_zones()
            if terminated:
                break
        self._steps += 1
        if self._time_limit:
            self._score -= 1.0 / self._time_limit
        truncated = bool(self._time_limit) and self._steps >= self._time_limit and not terminated
        if self.reward_mode == "binary":
            reward = 1.0 if (terminated and self._success) else 0.0
        else:
            reward = self._score - score_before
        self._ended = terminated or truncated
        return self._observe(), reward, terminated, truncated, self._info(done=terminated or truncated)

    def _touch_goals_and_zones(self) -> bool:
        """Collect goals the agent touches and apply zones; True if the episode ends."""
        data = self.data
        agent = data.xpos[self.world.agent_body]
        ax, ay, az = float(agent[0]), float(agent[1]), float(agent[2])
        for k, goal in enumerate(self.world.goals):
            if self._eaten[k]:
                continue
            gx, gy, gz = data.xpos[goal.body]
            reach = AGENT_RADIUS + goal.radius + EAT_MARGIN
            if (ax - gx) ** 2 + (ay - gy) ** 2 + (az - gz) ** 2 > reach * reach:
                continue
            self._eaten[k] = True
            self._score += goal.reward
            self._hide_goal(goal)
            if goal.reward > 0 and not goal.multi:
                self._success = True
                return True
            if goal.ends_episode:  # a bad goal
                return True
            if goal.multi and goal.reward > 0:
                self._multi_left -= 1
                if self._multi_left == 0:
                    self._success = True
                    return True
        for zone in self.world.zones:
            if az > AGENT_RADIUS + 0.2:
                break  # above the floor (on a ramp or a wall): zones do not act
            dx, dy = ax - zone.centre[0], ay - zone.centre[1]
            c, s = math.cos(zone.yaw), math.sin(zone.yaw)
            lx, ly = c * dx + s * dy, -s * dx + c * dy
            if abs(lx) <= zone.half[0] and abs(ly) <= zone.half[1]:
                if zone.kind == "death_zone":
                    self._score -= 1.0
                    return True
                # a hot zone: a small cost for each frame inside it
                self._score -= (10.0 / self._time_limit if self._time_limit else 0.01) / self.frames_per_step
        return False

    def _hide_goal(self, goal) -> None:
        """Move an eaten goal far below the floor, out of sight and out of reach."""
        model, data = self.world.model, self.data
        jnt = model.body_jntadr[goal.body]
        if jnt >= 0:
            adr = model.jnt_qposadr[jnt]
            data.qpos[adr:adr + 3] = (-100.0, -100.0, -100.0)
            data.qvel[model.jnt_dofadr[jnt]:model.jnt_dofadr[jnt] + 6] = 0.0
        else:
            model.body_pos[goal.body] = (-100.0, -100.0, -100.0)
        mujoco.mj_kinematics(model, data)

    # ------------------------------------------------------------------ views

    def _observe(self) -> np.ndarray:
        if is_dark(self._frame, self._arena.blackouts, self.decision_period):
            return np.zeros(self.observation_space.shape, dtype=np.uint8)
        return self._renderer.render(self.data, self.world.eye_camera, self.size, self.size, eye=True)

    def render(self):
        if self.render_mode != "rgb_array" or self.world is None:
            return None
        if self.render_view == "overhead":
            return self.render_overhead(self.render_size)
        return self.render_first_person(self.render_size)

    def render_first_person(self, size: int = 256) -> np.ndarray:
        self._check_render(size, "render_first_person")
        return self._renderer.render(self.data, self.world.eye_camera, size, size, eye=True)

    def render_overhead(self, size: int = 256) -> np.ndarray:
        """Top-down orthographic view of the whole 40 x 40 arena (1 unit of margin)."""
        self._check_render(size, "render_overhead")
        return self._renderer.render(self.data, self.world.overhead_camera, size, size)

    @staticmethod
    def overhead_pixel(pos, size: int = 256) -> tuple[int, int]:
        """(column, row) in ``render_overhead(size)`` of an arena position (x, y, z), y up."""
        x, _, z = pos
        col = (x + (OVERHEAD_EXTENT - ARENA_SIZE) / 2) / OVERHEAD_EXTENT * size
        row = (ARENA_SIZE + (OVERHEAD_EXTENT - ARENA_SIZE) / 2 - z) / OVERHEAD_EXTENT * size
        return int(round(col)), int(round(row))

    # ------------------------------------------------------------------ state

    @property
    def agent_position(self) -> np.ndarray:
        """The agent's centre in arena coordinates (x, y up, z)."""
        p = self.data.xpos[self.world.agent_body]
        return np.array([p[0], p[2] - AGENT_RADIUS, p[1]])

    @property
    def agent_velocity(self) -> np.ndarray:
        """The agent's velocity in arena coordinates (x, y up, z), units per second."""
        v = self.data.qvel[self.world.agent_velocity]
        return np.array([v[0], v[2], v[1]])

    @property
    def agent_rotation(self) -> float:
        """Degrees clockwise from +z, as in arena files."""
        yaw = self.data.qpos[self.world.agent_qpos[3]]
        return (90.0 - math.degrees(yaw)) % 360.0

    def _good_goals_left(self):
        """(x, y, z) floats (arena coordinates, base of the sphere) of each good goal not yet eaten."""
        xpos = self.data.xpos
        for k, g in enumerate(self.world.goals):
            if g.reward > 0 and not self._eaten[k]:
                p = xpos[g.body]
                yield float(p[0]), float(p[2]) - g.radius, float(p[1])

    def goal_positions(self) -> np.ndarray:
        """Positions (arena coordinates, base of the sphere) of the good goals not yet eaten."""
        return np.array(list(self._good_goals_left()), dtype=np.float64).reshape(-1, 3)

    def _nearest_goal(self, agent: np.ndarray) -> np.ndarray:
        """The row of ``goal_positions()`` nearest ``agent`` (the first of equals), NaNs if none.

        In plain floats: numpy's per-call cost on 3-vectors was a tenth of a step's own
        Python (issue 12); the squares add in numpy's order, so the choice is the same."""
        ax, ay, az = float(agent[0]), float(agent[1]), float(agent[2])
        best, nearest = math.inf, None
        for x, y, z in self._good_goals_left():
            d = (x - ax) ** 2 + (y - ay) ** 2 + (z - az) ** 2
            if d < best:
                best, nearest = d, (x, y, z)
        return np.array(nearest) if nearest is not None else np.full(3, np.nan)

    def _info(self, done: bool) -> dict:
        agent = self.agent_position
        goal = self._nearest_goal(agent)
        passed = None
        if done and self._arena.pass_mark is not None:
            passed = bool(self._score >= self._arena.pass_mark)
        return {
            "success": bool(self._success),
            "agent_pos": agent,
            "goal_pos": goal,
            "score": float(self._score),
            "passed": passed,
            "arena_index": int(self.arena_index),
            "steps": int(self._steps),
        }

    def _check_render(self, size: int, call: str) -> None:
        self._check_usable(call)
        if self.world is None:
            raise RuntimeError(f"call reset() before {call}()")
        _check_size(size, "size")
        self._ensure_renderer()

    def close(self):
        if self._renderer is not None:
            self._renderer.close()
            self._renderer = None
        self._closed = True
        super().close()


def _check_size(size, name: str) -> None:
    """Image sizes are whole pixels up to the offscreen buffer (a 100000-pixel view would ask for 28 GiB)."""
    if isinstance(size, (bool, np.bool_)) or not isinstance(size, (int, np.integer)):
        raise TypeError(f"{name} must be an integer number of pixels, got {type(size).__name__}")
    if not 1 <= size <= MAX_RENDER_SIZE:
        raise ValueError(f"{name} must be 1 to {MAX_RENDER_SIZE} pixels (sipp_pomdp.arena.world.MAX_RENDER_SIZE), "
                         f"got {size}")
