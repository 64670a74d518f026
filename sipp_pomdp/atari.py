"""Atari games through ale-py, with the evaluation protocol of Machado et al. (2018).

The protocol, as the RND paper uses it (all fields of ``AtariProtocol``,
readable on every env as ``env.protocol``):

- sticky actions: each emulator frame repeats the previous action with
  probability 0.25 (the only source of randomness; no no-op starts and no
  FIRE press at reset);
- frame-skip 4 with a max over the last two frames, 84x84 grayscale, a stack
  of the last 4 frames: observations are uint8 (N, 4, 84, 84);
- losing a life does not end the episode; an episode ends at game over or
  is truncated after 108,000 emulator frames (27,000 agent steps);
- the game's minimal action set (``full_action_space=False``);
- rewards are the raw game score increments, unclipped. Clipping for
  learning, if wanted, belongs to the agent (CleanRL's ppo_rnd_envpool.py
  learns from sign-clipped extrinsic rewards through envpool's
  ``reward_clip=True`` and logs raw scores; the atari_rnd presets do the same).

Raw scores of finished episodes: ``info["episode"]["r"]`` (raw game score),
``info["episode"]["l"]`` (agent steps) and ``info["episode"]["t"]``, valid
where ``info["_episode"]`` is True (Gymnasium's ``RecordEpisodeStatistics``).
``info["lives"]`` and ``info["episode_frame_number"]`` come from the ALE.

Vector envs use ``AutoresetMode.NEXT_STEP`` like every Gymnasium vector env:
the step after a done returns the new episode's first observation with
reward 0.

``make_atari_env(game)`` gives one such env (obs (4, 84, 84)) for code that
steps envs one by one (training does: see sipp_pomdp.vector.slots).

``protocol_record(env)`` is what a run keeps for provenance in
``RUN/protocol.yaml``: the protocol's fields, the action set, the backend
and the ale-py and Gymnasium versions.

Backends: ale-py's own ``AtariVectorEnv`` (steps all games in native
threads) when the installed ale-py has it; otherwise Gymnasium's
``AsyncVectorEnv`` over ``AtariPreprocessing`` + ``FrameStackObservation``.
"""

from __future__ import annotations

import dataclasses
import difflib
import functools
import re

import ale_py
import gymnasium as gym
import numpy as np
from ale_py import roms
from ale_py.env import AtariEnv
from gymnasium.wrappers import AtariPreprocessing, FrameStackObservation, TransformReward
from gymnasium.wrappers.vector import RecordEpisodeStatistics


@dataclasses.dataclass(frozen=True)
class AtariProtocol:
    """How an ALE game is played and scored (Machado et al. 2018)."""

    repeat_action_probability: float = 0.25  # sticky actions
    frameskip: int = 4
    frame_size: int = 84
    grayscale: bool = True
    frame_stack: int = 4
    terminal_on_life_loss: bool = False
    max_frames_per_episode: int = 108_000
    full_action_space: bool = False  # False = the game's minimal action set
    noop_max: int = 0  # randomness comes from sticky actions, not no-op starts
    fire_reset: bool = False
    maxpool: bool = True  # max over the last two frames of each skip (flicker)
    reward_clipping: bool = False  # raw game scores

    @property
    def max_agent_steps_per_episode(self) -> int:
        return self.max_frames_per_episode // self.frameskip

    def __post_init__(self):
        if not 0.0 <= self.repeat_action_probability <= 1.0:
            raise ValueError(f"repeat_action_probability must be in [0, 1], got {self.repeat_action_probability}")
        for name in ("frameskip", "frame_size", "frame_stack", "max_frames_per_episode"):
            if int(getattr(self, name)) < 1:
                raise ValueError(f"AtariProtocol.{name} must be >= 1, got {getattr(self, name)}")


MACHADO_PROTOCOL = AtariProtocol()


SIPP_GAMES = ("Gravitar", "Venture", "Solaris")  # the paper's hard-exploration games, as it spells them


def game_name(name: str) -> str:
    """A game's display name: 'ALE/Gravitar-v5', 'GravitarNoFrameskip-v4', 'gravitar' -> 'Gravitar'."""
    base = name.split("/")[-1]
    for suffix in ("-v5", "-v4", "-v0", "NoFrameskip", "Deterministic"):
        base = base.replace(suffix, "")
    for game in SIPP_GAMES:
        if base.lower() == game.lower():
            return game
    return base[:1].upper() + base[1:]


def rom_id(game: str) -> str:
    """The ALE ROM id of a game: "Gravitar", "gravitar", "ALE/Gravitar-v5",
    "GravitarNoFrameskip-v4" -> "gravitar"; "MontezumaRevenge" -> "montezuma_revenge"."""
    if not isinstance(game, str) or not game.strip():
        raise ValueError(f"Atari game must be a non-empty name such as 'Gravitar', got {game!r}")
    name = game.strip()
    name = name.removeprefix("ALE/")
    name = re.sub(r"-v\d+$", "", name)
    name = re.sub(r"(NoFrameskip|Deterministic)$", "", name)
    if not name.islower():
        name = re.sub(r"(?<=[a-z0-9])(?=[A-Z])", "_", name).lower()
    name = name.replace("-", "_")
    known = roms.get_all_rom_ids()
    if name not in known:
        close = difflib.get_close_matches(name, known, n=3)
        hint = f"; did you mean {', '.join(close)}?" if close else ""
        raise ValueError(f"unknown Atari game {game!r} (ROM id {name!r} is not in ale-py {_ale_version()}){hint}")
    return name


def _ale_version() -> str:
    return ale_py.__version__


def has_native_vector_env() -> bool:
    try:
        from ale_py.vector_env import AtariVectorEnv  # noqa: F401 - here: older ale-py has no vector env
    except ImportError:
        return False
    return True


def make_atari_vector_env(
    game: str,
    num_envs: int,
    seed: int | None = None,
    *,
    protocol: AtariProtocol = MACHADO_PROTOCOL,
    backend: str = "auto",
    num_threads: int = 0,
):
    """A vector env of ``num_envs`` copies of ``game`` played under ``protocol``.

    obs (N, 4, 84, 84) uint8; Discrete(minimal action set); float rewards (raw
    score). The first ``reset()`` without a seed uses ``seed`` (env i gets
    ``seed + i``). ``backend``: "auto", "ale" (ale-py's threaded vector env) or
    "gymnasium" (AsyncVectorEnv of single envs). ``num_threads`` (ale backend):
    0 lets the ALE choose.
    """
    if num_envs < 1:
        raise ValueError(f"num_envs must be >= 1, got {num_envs}")
    rom = rom_id(game)
    if backend == "auto":
        backend = "ale" if has_native_vector_env() else "gymnasium"
    if backend == "ale":
        env = ResetPaddedFrameStack(_make_ale_vector_env(rom, num_envs, protocol, num_threads), protocol.frame_stack)
    elif backend == "gymnasium":
        env = _make_gymnasium_vector_env(rom, num_envs, protocol)
    else:
        raise ValueError(f"backend must be 'auto', 'ale' or 'gymnasium', got {backend!r}")
    return AtariVectorEnv(env, game=rom, protocol=protocol, seed=seed, backend=backend)


def _make_ale_vector_env(rom: str, num_envs: int, protocol: AtariProtocol, num_threads: int):
    from ale_py.vector_env import AtariVectorEnv as ALEVectorEnv  # here: older ale-py has no vector env

    if not protocol.grayscale:
        raise ValueError("the Atari protocol here is grayscale; RGB observations are not supported")
    return ALEVectorEnv(
        rom,
        num_envs,
        num_threads=num_threads,
        max_num_frames_per_episode=protocol.max_frames_per_episode,
        repeat_action_probability=protocol.repeat_action_probability,
        full_action_space=protocol.full_action_space,
        img_height=protocol.frame_size,
        img_width=protocol.frame_size,
        grayscale=True,
        stack_num=1,  # stacked by ResetPaddedFrameStack: ALE's own stack pads with zeros
        frameskip=protocol.frameskip,
        maxpool=protocol.maxpool,
        noop_max=protocol.noop_max,
        episodic_life=protocol.terminal_on_life_loss,
        reward_clipping=protocol.reward_clipping,
        use_fire_reset=protocol.fire_reset,
    )


def make_atari_env(game: str, protocol: AtariProtocol = MACHADO_PROTOCOL) -> gym.Env:
    """One env of ``game`` under ``protocol``: obs (4, 84, 84) uint8, raw rewards.

    ``AtariPreprocessing`` + ``FrameStackObservation(padding_type="reset")``
    over ale-py's ``AtariEnv``; frame for frame the same as one env of
    ``make_atari_vector_env``. Seed it with ``reset(seed=...)``. Like the
    vector env it carries ``game``, ``protocol`` and ``backend``.
    """
    rom = rom_id(game)
    env = _make_single_env(rom, protocol)
    env.game, env.protocol, env.backend = rom, protocol, "gymnasium"
    return env


def protocol_record(env) -> dict:
    """How ``env`` (from ``make_atari_env`` or ``make_atari_vector_env``) plays
    its game, as plain data for a run's protocol.yaml: the ``AtariProtocol``
    fields, the derived step cap and action set, the backend ("ale": ale-py's
    native vector env; "gymnasium": ``AtariPreprocessing`` +
    ``FrameStackObservation`` over ale-py's ``AtariEnv``) and the versions."""
    protocol = env.protocol
    space = env.single_action_space if hasattr(env, "single_action_space") else env.action_space
    return {
        "game": env.game,
        **dataclasses.asdict(protocol),
        "max_agent_steps_per_episode": protocol.max_agent_steps_per_episode,
        "action_set": "full" if protocol.full_action_space else "minimal",
        "num_actions": int(space.n),
        "backend": env.backend,
        "ale_py": _ale_version(),
        "gymnasium": gym.__version__,
    }


def _make_single_env(rom: str, protocol: AtariProtocol):
    """One env of the Gymnasium backend (a module-level function so it pickles)."""
    if protocol.fire_reset or not protocol.maxpool or not protocol.grayscale:
        raise ValueError("the gymnasium backend supports fire_reset=False, maxpool=True, grayscale=True only")
    env = AtariEnv(
        game=rom,
        obs_type="rgb",
        frameskip=1,  # AtariPreprocessing skips and max-pools
        repeat_action_probability=protocol.repeat_action_probability,
        full_action_space=protocol.full_action_space,
        max_num_frames_per_episode=protocol.max_frames_per_episode,
    )
    env = AtariPreprocessing(
        env,
        noop_max=protocol.noop_max,
        frame_skip=protocol.frameskip,
        screen_size=protocol.frame_size,
        terminal_on_life_loss=protocol.terminal_on_life_loss,
        grayscale_obs=True,
        scale_obs=False,
    )
    if protocol.reward_clipping:
        env = TransformReward(env, np.sign)
    return FrameStackObservation(env, protocol.frame_stack, padding_type="reset")


def _make_gymnasium_vector_env(rom: str, num_envs: int, protocol: AtariProtocol):

    return gym.vector.AsyncVectorEnv([functools.partial(_make_single_env, rom, protocol)] * num_envs)


class ResetPaddedFrameStack(gym.vector.VectorWrapper):
    """Stack the last ``stack`` frames of a one-frame vector env, filling a new
    episode's stack with its first frame, exactly as
    ``FrameStackObservation(env, stack, padding_type="reset")`` does for one env
    (the contract every frame stack here follows; REPLAY rebuilds stacks that way)."""

    def __init__(self, env, stack: int):
        super().__init__(env)
        frame_shape = env.single_observation_space.shape[1:]
        self.single_observation_space = gym.spaces.Box(0, 255, (stack,) + frame_shape, np.uint8)
        self.observation_space = gym.vector.utils.batch_space(self.single_observation_space, self.num_envs)
        self._stack = np.zeros((self.num_envs, stack) + frame_shape, dtype=np.uint8)
        self._starting = np.zeros(self.num_envs, dtype=bool)  # this step's obs begins an episode (autoreset)

    def reset(self, *, seed=None, options=None):
        obs, info = self.env.reset(seed=seed, options=options)
        mask = np.ones(self.num_envs, bool) if not options or "reset_mask" not in options else options["reset_mask"]
        self._stack[mask] = obs[mask, :1]
        self._starting[mask] = False
        return self._stack.copy(), info

    def step(self, actions):
        obs, rewards, terminations, truncations, info = self.env.step(actions)
        self._stack[:, :-1] = self._stack[:, 1:]
        self._stack[:, -1] = obs[:, 0]
        self._stack[self._starting] = obs[self._starting, :1]
        self._starting = np.logical_or(terminations, truncations)
        return self._stack.copy(), rewards, terminations, truncations, info


class AtariVectorEnv(RecordEpisodeStatistics):
    """An ALE vector env under an ``AtariProtocol``: float raw-score rewards,
    episode scores in ``info["episode"]``, and ``game``, ``protocol`` and
    ``backend`` to inspect."""

    def __init__(self, env, *, game: str, protocol: AtariProtocol, seed: int | None, backend: str):
        super().__init__(env)
        self.game = game
        self.protocol = protocol
        self.backend = backend
        self._first_seed = seed

    def reset(self, *, seed=None, options=None):
        if seed is None and self._first_seed is not None:
            seed = self._first_seed
        self._first_seed = None
        return super().reset(seed=seed, options=options)

    def step(self, actions):
        actions = np.asarray(actions)
        if actions.dtype not in (np.int32, np.int64):
            actions = actions.astype(np.int64)
        obs, rewards, terminations, truncations, infos = super().step(actions)
        return obs, np.asarray(rewards, dtype=np.float64), terminations, truncations, infos

    def __repr__(self) -> str:
        return f"AtariVectorEnv({self.game!r}, num_envs={self.num_envs}, backend={self.backend!r}, {self.protocol})"
