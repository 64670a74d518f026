"""Env slots: N frame-stacked envs stepped one by one, so that one can pause.

Why not a Gymnasium vector env: a vector env steps every sub-env at once,
but REPLAY needs a slot's live env to stand still while that slot plays back
a stored episode (the replayed steps are not interactions). Stepping all
envs and discarding the paused ones' transitions would waste renders and
change the env's episodes. So each slot owns a single env (the same
``FrameStackObservation(env, 4, padding_type="reset")`` the vector env would
hold) and is stepped only when it acts. When an episode ends the env resets
at once (Gymnasium's same-step autoreset): the final observation is returned
beside the next episode's first one, which waits, untouched, while the slot
replays.

``EnvSlots`` steps the envs in this process, one after another.
``ProcessEnvSlots`` gives the same interface with the envs split over worker
processes (each owns a contiguous block of slots and steps only the slots it
is sent), so rendering runs on all cores while the learner waits for it; it
starts workers with ``forkserver`` so no GL state is inherited.
"""

from __future__ import annotations

import multiprocessing
import traceback
from dataclasses import dataclass
from typing import Any, Callable

import gymnasium as gym
import numpy as np


@dataclass
class SlotStep:
    obs: np.ndarray              # the observation to act on next (the reset obs after an episode ended)
    reward: float
    terminated: bool
    truncated: bool
    final_obs: np.ndarray | None  # the episode's last observation when it ended, else None
    info: dict[str, Any]          # the step's info (the final step's info when it ended)

    @property
    def ended(self) -> bool:
        return self.terminated or self.truncated


class EnvSlots:
    """A list of single envs with per-slot ``step`` and same-step autoreset."""

    def __init__(self, env_fns: list[Callable[[], gym.Env]]):
        if not env_fns:
            raise ValueError("need at least one env")
        self.envs = [fn() for fn in env_fns]
        self.single_observation_space = self.envs[0].observation_space
        self.single_action_space = self.envs[0].action_space
        if not isinstance(self.single_action_space, gym.spaces.Discrete):
            raise ValueError(f"PPO here needs a Discrete action space, got {self.single_action_space}")

    @property
    def num_envs(self) -> int:
        return len(self.envs)

    def reset(self, seeds: list[int]) -> np.ndarray:
        """Reset every env with its own seed -> stacked observations (N, *obs_shape)."""
        return np.stack([env.reset(seed=int(s))[0] for env, s in zip(self.envs, seeds)])

    def step_many(self, actions: dict[int, int]) -> dict[int, SlotStep]:
        """Step only the slots in ``actions`` (slot -> action); the others stay paused."""
        return {i: self.step(i, a) for i, a in actions.items()}

    def step(self, i: int, action: int) -> SlotStep:
        obs, reward, terminated, truncated, info = self.envs[i].step(int(action))
        if not (terminated or truncated):
            return SlotStep(obs, float(reward), False, False, None, info)
        next_obs, _ = self.envs[i].reset()
        return SlotStep(next_obs, float(reward), bool(terminated), bool(truncated), obs, info)

    def close(self) -> None:
        for env in self.envs:
            env.close()


def _worker(conn, env_fns) -> None:
    """A worker process: owns ``env_fns``' envs, answers reset/step/close."""
    try:
        slots = EnvSlots(env_fns)
        conn.send(("ok", (slots.single_observation_space, slots.single_action_space)))
        while True:
            command, data = conn.recv()
            if command == "reset":
                conn.send(("ok", slots.reset(data)))
            elif command == "step":
                conn.send(("ok", slots.step_many(data)))
            elif command == "close":
                slots.close()
                conn.send(("ok", None))
                return
    except (KeyboardInterrupt, EOFError, BrokenPipeError, ConnectionResetError):
        return  # the training process went away (stopped or killed): nothing to report to
    except Exception:  # noqa: BLE001 - the main process re-raises it with the worker's traceback
        try:
            conn.send(("error", traceback.format_exc()))
        except OSError:
            pass


class ProcessEnvSlots:
    """``EnvSlots`` with the envs in ``workers`` processes (blocks of slots)."""

    def __init__(self, env_fns: list[Callable[[], gym.Env]], workers: int):
        if not env_fns:
            raise ValueError("need at least one env")
        workers = max(1, min(workers, len(env_fns)))
        ctx = multiprocessing.get_context("forkserver")
        bounds = np.linspace(0, len(env_fns), workers + 1).round().astype(int)
        self.blocks = [range(bounds[w], bounds[w + 1]) for w in range(workers)]
        self.conns, self.procs = [], []
        for block in self.blocks:
            parent, child = ctx.Pipe()
            proc = ctx.Process(target=_worker, args=(child, [env_fns[i] for i in block]), daemon=True)
            proc.start()
            child.close()
            self.conns.append(parent)
            self.procs.append(proc)
        self.single_observation_space, self.single_action_space = [self._receive(c) for c in self.conns][0]
        self._num_envs = len(env_fns)

    @property
    def num_envs(self) -> int:
        return self._num_envs

    def _receive(self, conn):
        try:
            status, payload = conn.recv()
        except EOFError:
            self.close()
            raise RuntimeError("an env worker process died (see its error above)") from None
        if status == "error":
            self.close()
            raise RuntimeError(f"an env worker failed:\n{payload}")
        return payload

    def reset(self, seeds: list[int]) -> np.ndarray:
        for conn, block in zip(self.conns, self.blocks):
            conn.send(("reset", [seeds[i] for i in block]))
        return np.concatenate([self._receive(conn) for conn in self.conns])

    def step_many(self, actions: dict[int, int]) -> dict[int, SlotStep]:
        asked = []
        for w, (conn, block) in enumerate(zip(self.conns, self.blocks)):
            mine = {i - block.start: a for i, a in actions.items() if i in block}
            if mine:
                conn.send(("step", mine))
                asked.append(w)
        results = {}
        for w in asked:
            start = self.blocks[w].start
            results.update({start + i: r for i, r in self._receive(self.conns[w]).items()})
        return results

    def close(self) -> None:
        for conn, proc in zip(self.conns, self.procs):
            try:
                if proc.is_alive():
                    conn.send(("close", None))
                    conn.recv()
            except (BrokenPipeError, EOFError, OSError):
                pass
            proc.join(timeout=5)
            if proc.is_alive():
                proc.terminate()
        self.conns, self.procs = [], []


def make_slots(env_fns: list[Callable[[], gym.Env]], workers: int = 0):
    """In-process slots (``workers`` = 0) or ``workers`` env processes."""
    return ProcessEnvSlots(env_fns, workers) if workers > 0 else EnvSlots(env_fns)
