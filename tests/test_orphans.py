"""No orphans (issue 25): when a training process dies, however it dies, its env worker
processes exit too, even one busy in a long step (the sweep's side is in test_sweep.py)."""

import os
import signal
import subprocess
import sys
import time

import pytest

# An env whose step takes two minutes, stepped by this process and by one forkserver worker.
SLOW_STEP = """
import time
import gymnasium as gym
import numpy as np
from sipp_pomdp.vector.slots import ProcessEnvSlots

class Slow(gym.Env):
    observation_space = gym.spaces.Box(0, 255, (2,), np.uint8)
    action_space = gym.spaces.Discrete(9)

    def reset(self, *, seed=None, options=None):
        return np.zeros(2, np.uint8), {}

    def step(self, action):
        time.sleep(120)
        return np.zeros(2, np.uint8), 0.0, False, False, {}

slots = ProcessEnvSlots([Slow, Slow], workers=1)
slots.reset([0, 1])
print(slots.procs[0].pid, flush=True)
slots.step_many({0: 0, 1: 0})  # slot 1 in the worker, slot 0 here: both asleep in step
"""


def test_env_workers_exit_when_their_training_process_is_killed_mid_step():
    psutil = pytest.importorskip("psutil")
    proc = subprocess.Popen([sys.executable, "-c", SLOW_STEP], stdout=subprocess.PIPE, text=True)
    children = []
    try:
        worker = psutil.Process(int(proc.stdout.readline()))
        children = psutil.Process(proc.pid).children(recursive=True)  # the forkserver and its worker
        assert worker in children
        time.sleep(1.0)  # the worker is in its step now
        os.kill(proc.pid, signal.SIGKILL)
        proc.wait()
        gone, alive = psutil.wait_procs(children, timeout=10)
        assert not alive, [(p.pid, p.name()) for p in alive]  # the old code: alive for the step's 2 minutes
    finally:
        if proc.poll() is None:
            proc.kill()
        for child in children:
            try:
                child.kill()
            except psutil.Error:
                pass
