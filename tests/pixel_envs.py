"""Tiny Gymnasium envs for `train --gym` (tests only): `sipp-pomdp train --gym pixel_envs:Flash-v0`
imports this module, which registers them, as `gymnasium.make('module:Id')` does.

Flash: a 32x40 RGB frame lights up in one of two colours; action 0 after red or 1 after blue gives
reward 1. Episodes last 8 steps. FlashGray: the same as a 32x40 grayscale HxW frame.
Continuous: the same frames with a Box action space (refused by --gym).
"""

import gymnasium as gym
import numpy as np


class Flash(gym.Env):
    def __init__(self, gray: bool = False, continuous: bool = False, length: int = 8):
        shape = (32, 40) if gray else (32, 40, 3)
        self.observation_space = gym.spaces.Box(0, 255, shape, np.uint8)
        self.action_space = gym.spaces.Box(-1, 1, (2,)) if continuous else gym.spaces.Discrete(2)
        self.gray, self.length = gray, length

    def _obs(self):
        frame = np.zeros((32, 40, 3), np.uint8)
        frame[..., 0 if self.colour == 0 else 2] = 200
        return frame[..., 0] + frame[..., 2] // 2 if self.gray else frame

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        self.t, self.colour = 0, int(self.np_random.integers(2))
        return self._obs(), {}

    def step(self, action):
        reward = float(int(action) == self.colour)
        self.t += 1
        self.colour = int(self.np_random.integers(2))
        return self._obs(), reward, False, self.t >= self.length, {}


gym.register("Flash-v0", entry_point=Flash)
gym.register("FlashGray-v0", entry_point=Flash, kwargs={"gray": True})
gym.register("Continuous-v0", entry_point=Flash, kwargs={"continuous": True})
