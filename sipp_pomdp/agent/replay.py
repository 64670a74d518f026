"""REPLAY (SIPP, "Match or Replay"; DESIGN.md) behind one seam.

``Replay`` owns the imitation buffer, one recorder per env slot and the
slots' playbacks, and decides which slots replay. ``PPO.collect`` asks it a
few questions (is slot i replaying, what does it observe, which action, the
stored step) and tells it what the live envs did; nothing else of REPLAY is
in the PPO loop.

Two draws (``replay.draw``):

- ``segment`` (default; Algorithm 2 with vector envs): at the start of every
  rollout each slot, with probability ``replay.prob`` and a non-empty
  buffer, fills its whole ``n_steps`` segment from the buffer: stored
  episodes back to back, a new one sampled when one ends. A replay still
  running at the segment's end simply stops; the next segment draws afresh.
  The live env and its recorder stay paused meanwhile and continue in the
  slot's next live segment. Once the buffer holds an episode, the replayed
  share of steps is about epsilon whatever the episodes' lengths.
- ``episode`` (the ablation; the behaviour before the segment draw): at each
  of a slot's episode boundaries, live or replayed, it replays a stored
  episode with probability ``replay.prob``, else resumes its live env. The
  replayed share then collapses when stored episodes are much shorter than
  live ones.

Runs written before ``replay.draw`` existed used the episode draw, so a
config without the field resumes with it.
"""

from __future__ import annotations

import numpy as np

from sipp_pomdp.agent.imitation import EpisodeRecorder, ImitationBuffer, Playback

DRAWS = ("segment", "episode")


def draw_of(replay_cfg: dict) -> str:
    """The config's draw; a run from before the field existed used ``episode``."""
    return replay_cfg.get("draw", "episode")


class Replay:
    """The imitation buffer, the slots' recorders and playbacks, and the draw.

    ``rng`` is the PPO's generator (shared, so that the episode draw consumes
    it exactly as before this class existed)."""

    def __init__(self, replay_cfg: dict, num_envs: int, stack_size: int, rng: np.random.Generator):
        self.draw = draw_of(replay_cfg)
        if self.draw not in DRAWS:
            raise ValueError(f"replay.draw must be one of {', '.join(DRAWS)}, got {self.draw!r}")
        if replay_cfg["logp"] not in ("current", "zero"):
            raise ValueError(f"replay.logp must be 'current' or 'zero', got {replay_cfg['logp']!r}")
        self.prob = float(replay_cfg["prob"])
        self.zero_logp = replay_cfg["logp"] == "zero"  # PPO+D: replayed actions had probability 1
        self.stack_size = stack_size
        self.rng = rng
        self.buffer = ImitationBuffer(replay_cfg["buffer_size"], replay_cfg["threshold"])
        self.recorders = [EpisodeRecorder() for _ in range(num_envs)]
        self.playback: list[Playback | None] = [None] * num_envs

    # ------------------------------------------------------------------ the draw

    def _draw(self) -> bool:
        """One Bernoulli(epsilon) draw; never with an empty buffer (and then no number is drawn)."""
        return len(self.buffer) > 0 and self.rng.random() < self.prob

    def _play_a_stored_episode(self, i: int) -> None:
        self.playback[i] = Playback(self.buffer.sample(self.rng), self.stack_size)

    def start(self, i: int, obs: np.ndarray) -> None:
        """Slot i's live env was reset to ``obs``: record from it; no replay is in progress."""
        self.playback[i] = None
        self.recorders[i].start(obs)

    def begin_rollout(self) -> None:
        """Segment draw: decide for every slot whether this rollout's segment is replayed."""
        if self.draw != "segment":
            return
        for i in range(len(self.playback)):
            if self._draw():
                self._play_a_stored_episode(i)
            else:
                self.playback[i] = None

    # ------------------------------------------------------------------ a replaying slot

    def replaying(self, i: int) -> bool:
        return self.playback[i] is not None

    def observation(self, i: int) -> np.ndarray:
        """The replayed episode's current frame stack, rebuilt as the live wrapper built it."""
        return self.playback[i].obs()

    def action(self, i: int) -> int:
        return self.playback[i].action()

    def step(self, i: int) -> tuple[float, bool, bool, np.ndarray | None]:
        """Slot i's replayed step -> (reward, ended, truncated, final obs if ended else None).

        When the stored episode ends, the segment draw plays the next one back
        to back; the episode draw draws again (replay or resume live)."""
        reward, ended, truncated, final_obs = self.playback[i].step()
        if ended:
            if self.draw == "segment":
                self._play_a_stored_episode(i)
            elif self._draw():
                self._play_a_stored_episode(i)
            else:
                self.playback[i] = None  # the paused live env (and its recorder) go on
        return reward, ended, truncated, final_obs

    # ------------------------------------------------------------------ a live slot

    def record(self, i: int, action: int, reward: float, next_obs: np.ndarray) -> None:
        """A live step of slot i; ``next_obs`` is the final observation when the episode ended."""
        self.recorders[i].step(action, reward, next_obs)

    def episode_ended(self, i: int, terminated: bool, reset_obs: np.ndarray) -> None:
        """Slot i's live episode ended and its env reset to ``reset_obs``: offer the episode
        to the buffer and record the next one from the reset. The episode draw then
        decides whether the slot replays before it acts live again."""
        self.buffer.add(self.recorders[i].finish(terminated=terminated))
        self.recorders[i].start(reset_obs)
        if self.draw == "episode" and self._draw():
            self._play_a_stored_episode(i)
