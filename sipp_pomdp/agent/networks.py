"""The SIPP paper's actor-critic: the Nature CNN (Mnih et al. 2015) with a
policy head and a value head (and, with RND, an intrinsic value head).

Observations arrive as the uint8 frame stacks the vector env gives:
(B, 4, 84, 84, 3) for the RGB arenas (12 input channels) or (B, 4, 84, 84)
for Atari (4 channels). They stay uint8 until they reach the network's
device, where ``forward`` turns them into floats in [0, 1]. On CPU the
convolutions run in ``channels_last`` layout, which the arena stacks give for
free: (B, 4, H, W, 3) -> (B, H, W, 12) is already pixel-major.
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

from sipp_pomdp.agent.memory import RecurrentCore
from sipp_pomdp.agent.precision import autocast


def layer_init(layer: nn.Module, std: float = math.sqrt(2), bias: float = 0.0) -> nn.Module:
    """Orthogonal weights, constant bias (the PPO implementation details of Huang et al.)."""
    nn.init.orthogonal_(layer.weight, std)
    nn.init.constant_(layer.bias, bias)
    return layer


def nature_cnn(in_channels: int, features: int, activation: type[nn.Module] = nn.ReLU) -> list[nn.Module]:
    """The Nature CNN's layers (Mnih et al. 2015): three ``activation``-ed convolutions of
    84x84 inputs, then one linear layer to ``features``. The actor-critic's trunk and both
    of RND's networks; a list, so each extends it and its state_dict keys stay ``0.`` to ``7.``."""
    return [
        layer_init(nn.Conv2d(in_channels, 32, 8, stride=4)), activation(),
        layer_init(nn.Conv2d(32, 64, 4, stride=2)), activation(),
        layer_init(nn.Conv2d(64, 64, 3, stride=1)), activation(),
        nn.Flatten(),
        layer_init(nn.Linear(64 * 7 * 7, features)),
    ]


def input_channels(obs_shape: tuple[int, ...]) -> int:
    """Channels the CNN sees: (4, 84, 84, 3) -> 12, (4, 84, 84) -> 4."""
    if len(obs_shape) == 4 and obs_shape[1:] == (84, 84, 3):
        return obs_shape[0] * 3
    if len(obs_shape) == 3 and obs_shape[1:] == (84, 84):
        return obs_shape[0]
    raise ValueError(
        f"the Nature CNN takes frame stacks of shape (stack, 84, 84, 3) (RGB) or (stack, 84, 84) "
        f"(grayscale), got {tuple(obs_shape)}"
    )


class ActorCritic(nn.Module):
    """Nature CNN trunk -> 512 features [-> a GRU or LSTM cell, ``memory``] -> policy logits,
    extrinsic value and (``intrinsic_value=True``) an intrinsic value for RND."""

    def __init__(self, obs_shape: tuple[int, ...], num_actions: int, intrinsic_value: bool = False,
                 channels_last: bool = True, precision: str = "fp32", memory: str = "none"):
        super().__init__()
        self.precision = precision  # fp32 | bf16: the trunk's autocast (sipp_pomdp.agent.precision)
        self.obs_shape = tuple(int(d) for d in obs_shape)
        self.num_actions = int(num_actions)
        self.rgb = len(self.obs_shape) == 4
        self.channels_last = channels_last
        self.trunk = nn.Sequential(*nature_cnn(input_channels(self.obs_shape), 512), nn.ReLU())
        self.policy = layer_init(nn.Linear(512, self.num_actions), std=0.01)
        self.value = layer_init(nn.Linear(512, 1), std=1.0)
        self.value_int = layer_init(nn.Linear(512, 1), std=1.0) if intrinsic_value else None
        self.core = RecurrentCore(memory) if memory != "none" else None  # sipp_pomdp.agent.memory
        if channels_last:
            self.to(memory_format=torch.channels_last)

    @property
    def device(self) -> torch.device:
        return self.policy.weight.device

    def arrange(self, obs) -> torch.Tensor:
        """uint8 stacks (B, *obs_shape) on any device -> uint8 (B, C, 84, 84) on ours, laid out as
        the trunk reads it (channels_last on CPU).

        The layout change is a strided uint8 copy that costs more than the trunk's forward
        on CPU (22 ms for a 146-sample minibatch, issue 12), so PPO's update arranges its
        batch once and passes ``arranged=True`` for each minibatch of each epoch."""
        x = torch.as_tensor(obs).to(self.device, non_blocking=True)
        if tuple(x.shape[1:]) != self.obs_shape:
            raise ValueError(f"expected observations of shape (B, {self.obs_shape}), got {tuple(x.shape)}")
        if self.rgb:  # (B, F, H, W, 3) -> (B, H, W, F*3) -> a channels_last (B, F*3, H, W) view
            b, f, h, w, c = x.shape
            x = x.permute(0, 2, 3, 1, 4).reshape(b, h, w, f * c).permute(0, 3, 1, 2)
        return x.contiguous(memory_format=torch.channels_last if self.channels_last else torch.contiguous_format)

    def preprocess(self, obs, arranged: bool = False) -> torch.Tensor:
        """uint8 stacks (or ``arrange``'s output) -> the trunk's input in [0, 1]: float32, or
        bfloat16 under bf16, converted straight from uint8 (the values autocast would give
        from float32, one pass fewer: 0..255 are exact in bfloat16 and the scaling rounds once)."""
        if arranged and tuple(obs.shape[1:]) != self.input_shape:  # (arrange checks stacks' shape)
            raise ValueError(f"expected arranged observations of shape (B, {self.input_shape}), got {tuple(obs.shape)}")
        x = obs if arranged else self.arrange(obs)
        dtype = torch.bfloat16 if self.precision == "bf16" else torch.float32
        return x.to(dtype).mul_(1.0 / 255.0)

    @property
    def input_shape(self) -> tuple[int, int, int]:
        """(C, 84, 84): what ``arrange`` gives per sample."""
        return (input_channels(self.obs_shape),) + self.obs_shape[-3:-1] if self.rgb else self.obs_shape

    def forward(self, obs, arranged: bool = False):
        """-> (logits (B, A), value (B,), intrinsic value (B,) or None), all float32.

        ``arranged``: ``obs`` is ``arrange``'s output, not frame stacks.
        Under bf16 only the trunk runs in bfloat16; the heads take its features
        as float32, so logits (and so log-probabilities and PPO's ratios) keep
        fp32 resolution."""
        if self.core is not None:
            raise TypeError("a recurrent model (ppo.memory) steps with step(obs, hidden), not forward(obs)")
        return self.heads(self.features(obs, arranged))

    def features(self, obs, arranged: bool = False) -> torch.Tensor:
        """The trunk's 512 features, float32 (the trunk itself under the precision's autocast)."""
        x = self.preprocess(obs, arranged)
        with autocast(self.precision, self.device):
            hidden = self.trunk(x)
        return hidden.float()

    def heads(self, hidden: torch.Tensor):
        """Features (B, 512) -> (logits, value, intrinsic value or None)."""
        value_int = self.value_int(hidden).squeeze(-1) if self.value_int is not None else None
        return self.policy(hidden), self.value(hidden).squeeze(-1), value_int

    def step(self, obs, hidden: torch.Tensor | None, arranged: bool = False):
        """-> (logits, value, intrinsic value or None, new hidden or None): ``forward`` for any
        model, one recurrent step where there is a core (``hidden``: (B, core.hidden_size))."""
        if self.core is None:
            return (*self.heads(self.features(obs, arranged)), None)
        out, new_hidden = self.core.step(self.features(obs, arranged), hidden.to(self.device))
        return (*self.heads(out), new_hidden)

    def sequence(self, obs, stored: torch.Tensor, starts: torch.Tensor):
        """Arranged obs of L x m samples (t-major) -> the heads' outputs for the L x m samples,
        running the core along each of the m sequences (sipp_pomdp.agent.memory)."""
        length, m = starts.shape
        features = self.features(obs, arranged=True).reshape(length, m, -1)
        out = self.core.sequence(features, stored, starts)
        return self.heads(out.reshape(length * m, -1))


def gumbel_argmax(logits: np.ndarray, rngs: list[np.random.Generator]) -> np.ndarray:
    """Sample one action per row of ``logits`` using that row's own generator,
    so a row's draw does not depend on how many rows share the batch."""
    noise = np.stack([rng.gumbel(size=logits.shape[1]) for rng in rngs])
    return np.argmax(logits + noise, axis=1)


class Policy:
    """A trained actor for evaluation and video: uint8 stacks in, actions out. A recurrent
    model keeps a hidden state per env slot (``slots`` of ``act``), from zero after ``reset``."""

    def __init__(self, model: ActorCritic):
        self.model = model.eval()
        self.hidden: dict[int, torch.Tensor] = {}

    @property
    def recurrent(self) -> bool:
        return self.model.core is not None

    def reset(self, slot: int = 0) -> None:
        """Slot ``slot`` starts an episode: its hidden state goes back to zero."""
        self.hidden.pop(slot, None)

    @property
    def obs_shape(self) -> tuple[int, ...]:
        return self.model.obs_shape

    @torch.inference_mode()
    def logits(self, obs, slots: list[int] | None = None) -> np.ndarray:
        if not self.recurrent:
            logits, _, _ = self.model(obs)
            return logits.float().cpu().numpy()
        slots = list(range(len(obs))) if slots is None else list(slots)
        zero = self.model.core.zeros(1, self.model.device)[0]
        hidden = torch.stack([self.hidden.get(k, zero) for k in slots])
        logits, _, _, new_hidden = self.model.step(obs, hidden)
        for k, h in zip(slots, new_hidden):
            self.hidden[k] = h
        return logits.float().cpu().numpy()

    def act(self, obs, deterministic: bool = False, rngs: list[np.random.Generator] | None = None,
            slots: list[int] | None = None) -> np.ndarray:
        """Actions for a batch of stacks as the vector env gives them.

        ``deterministic`` takes the most probable action; otherwise one action is
        sampled per row, from ``rngs[i]`` when given (reproducible per episode)
        or from torch's global generator.
        """
        logits = self.logits(obs, slots)
        if deterministic:
            return logits.argmax(axis=1)
        if rngs is not None:
            return gumbel_argmax(logits, rngs)
        return torch.distributions.Categorical(logits=torch.from_numpy(logits)).sample().numpy()
