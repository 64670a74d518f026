"""The recurrent core (``ppo.memory: gru | lstm``) behind one seam.

``RecurrentCore`` is the network's cell; ``SlotMemory`` is what PPO calls, from
named places only: ``PPO.start`` (``start``: every state from zero),
``PPO.collect`` (``store`` the state each step starts from, ``carry`` the new
one) and ``PPO.update`` (``minibatches`` of whole env sequences and their
``forward``), and the checkpoint (``state_dict``).

A recurrent PPO in the manner of CleanRL's ``ppo_atari_lstm.py``: a GRU or
LSTM cell between the Nature CNN's 512 features and the heads, updated on
minibatches of whole env sequences, the hidden state carried from step to
step and multiplied by (1 - done) at every episode's end. PPO+D's recurrent
policy (compsciencelab/pytorchrl) carries it the same way through its demos.

With REPLAY one state per slot is enough, and this is why: a slot starts a
replay only at an episode boundary (replay.py), so its paused live episode
is always at its first step, whose own state is zero; the replay then runs
its own state from zero at its first stored step, carries it through the
episode, across rollout boundaries, and its end zeroes it again for the live
episode that resumes (or the next replay). Each step stores the state its
forward started from and a flag ``starts[t]``, an episode's first step
(stored state zero); the update runs each sequence from its first stored
state and takes the stored state again at each flagged step, which is
CleanRL's (1 - done) rule.

When there are more minibatches than env slots, each slot's rollout is split
into equal chunks; a chunk starts from the hidden state stored at its first
step. A resumed run's live episodes restart, so every hidden state starts at
zero after ``--resume``, a replay restored in progress included (its next
step is flagged as a start).
"""

from __future__ import annotations

import math

import numpy as np
import torch
from torch import nn

MEMORIES = ("none", "gru", "lstm")
FEATURES = 512


class RecurrentCore(nn.Module):
    """A GRU or LSTM cell on the trunk's features. The hidden state is one (B, hidden_size)
    tensor: h for the GRU, h and c side by side for the LSTM."""

    def __init__(self, kind: str, features: int = FEATURES):
        super().__init__()
        if kind not in ("gru", "lstm"):
            raise ValueError(f"ppo.memory must be one of {', '.join(MEMORIES)}, got {kind!r}")
        self.kind = kind
        self.features = features
        self.cell = nn.GRUCell(features, features) if kind == "gru" else nn.LSTMCell(features, features)
        # the update's sequences project every step's input in one matmul before the loop, not one
        # per step and cell (bench learner --levers cell; docs/learner_speed.md)
        self.hoist = True
        for name, param in self.cell.named_parameters():  # CleanRL ppo_atari_lstm.py: orthogonal 1.0, bias 0
            if "bias" in name:
                nn.init.constant_(param, 0.0)
            else:
                nn.init.orthogonal_(param, 1.0)

    @property
    def hidden_size(self) -> int:
        return self.features * (2 if self.kind == "lstm" else 1)

    def zeros(self, batch: int, device=None) -> torch.Tensor:
        return torch.zeros(batch, self.hidden_size, device=device)

    def step(self, x: torch.Tensor, hidden: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """One step: features (B, F) and hidden (B, H) -> (output (B, F), new hidden (B, H))."""
        if self.kind == "gru":
            h = self.cell(x, hidden)
            return h, h
        h, c = self.cell(x, (hidden[:, :self.features], hidden[:, self.features:]))
        return h, torch.cat([h, c], dim=1)

    def sequence(self, x: torch.Tensor, stored: torch.Tensor, starts: torch.Tensor) -> torch.Tensor:
        """Features (L, B, F) of B sequences of L steps -> outputs (L, B, F). ``stored`` (L, B, H)
        are the hidden states the collection started each step from; at step 0 and wherever
        ``starts`` (L, B) is set, the stored state is taken instead of the carried one. ``hoist``:
        the input's share of every step's gates is one matmul over the whole sequence."""
        inputs = nn.functional.linear(x, self.cell.weight_ih, self.cell.bias_ih) if self.hoist else x
        hidden = stored[0]
        outputs = []
        for t in range(x.shape[0]):
            if t > 0:
                hidden = torch.where(starts[t, :, None], stored[t], hidden)
            out, hidden = self._projected_step(inputs[t], hidden) if self.hoist else self.step(x[t], hidden)
            outputs.append(out)
        return torch.stack(outputs)

    def _projected_step(self, gi: torch.Tensor, hidden: torch.Tensor) -> tuple[torch.Tensor, torch.Tensor]:
        """``step`` given the input's share of the gates, ``gi`` = x W_ih^T + b_ih (torch's GRUCell
        and LSTMCell equations)."""
        f = self.features
        h = hidden[:, :f]
        gh = nn.functional.linear(h, self.cell.weight_hh, self.cell.bias_hh)
        if self.kind == "gru":
            i_r, i_z, i_n = gi.chunk(3, dim=1)
            h_r, h_z, h_n = gh.chunk(3, dim=1)
            r, z = torch.sigmoid(i_r + h_r), torch.sigmoid(i_z + h_z)
            n = torch.tanh(i_n + r * h_n)
            h = n + z * (h - n)
            return h, h
        i, g_f, g, o = (gi + gh).chunk(4, dim=1)
        c = torch.sigmoid(g_f) * hidden[:, f:] + torch.sigmoid(i) * torch.tanh(g)
        h = torch.sigmoid(o) * torch.tanh(c)
        return h, torch.cat([h, c], dim=1)


def sequence_minibatches(n_steps: int, num_envs: int, minibatches: int,
                         generator: torch.Generator | None = None) -> list[torch.Tensor]:
    """Minibatches of whole env sequences as flat sample indices into the (T, N) rollout
    flattened t-major (index t * N + i), each (L, m): L steps of m sequences. With more
    minibatches than slots each slot's rollout is cut into the fewest equal chunks that give
    every minibatch at least one sequence."""
    chunks = max(1, math.ceil(minibatches / num_envs))
    while n_steps % chunks:
        chunks += 1  # equal chunks: the smallest count >= the one needed that divides n_steps
    length = n_steps // chunks
    slots = torch.arange(num_envs).repeat(chunks)            # sequence k: slot k % N, chunk k // N
    firsts = torch.arange(chunks).repeat_interleave(num_envs) * length
    order = torch.randperm(len(slots), generator=generator)
    out = []
    for group in order.tensor_split(minibatches):
        t = firsts[group][None, :] + torch.arange(length)[:, None]  # (L, m)
        out.append(t * num_envs + slots[group][None, :])
    return out


class SlotMemory:
    """The recurrent core's state per env slot, and the sequences the update replays it on."""

    def __init__(self, core: RecurrentCore, num_envs: int, n_steps: int, minibatches: int):
        self.core, self.num_envs = core, num_envs
        self.n_steps, self.minibatches_per_epoch = n_steps, minibatches
        self.hidden = core.zeros(num_envs)  # checkpointed, and zeroed by start: a resumed run's episodes restart
        self.episode_start = np.ones(num_envs, bool)  # the slot's next step begins an episode

    def start(self) -> None:
        """Fresh live episodes, a restored replay too: every state from zero. A new tensor, not
        zero_(): after a collect the state is an inference tensor (collect runs under
        torch.inference_mode), which refuses in-place updates outside it."""
        self.hidden = self.core.zeros(self.num_envs)
        self.episode_start[:] = True

    def store(self, storage, t: int) -> None:
        """The state step t starts from, and which slots start an episode there, for the update."""
        storage.hidden[t], storage.starts[t] = self.hidden, torch.from_numpy(self.episode_start)

    def carry(self, new_hidden: torch.Tensor, ends: np.ndarray) -> None:
        """The state after a step, carried; from zero after an episode's end, live or replayed."""
        self.hidden = new_hidden.cpu() * torch.from_numpy(1.0 - ends)[:, None]
        self.episode_start = ends > 0

    def minibatches(self, device: torch.device) -> list[torch.Tensor]:
        """One epoch's minibatches of whole env sequences, each (L, m) (``sequence_minibatches``)."""
        return [i.to(device) for i in sequence_minibatches(self.n_steps, self.num_envs, self.minibatches_per_epoch)]

    @staticmethod
    def forward(model, obs: torch.Tensor, batch: dict, idx: torch.Tensor):
        """The network's outputs for a minibatch of sequences, flattened t-major."""
        return model.sequence(model.take(obs, idx.flatten()), batch["hidden"][idx], batch["starts"][idx])

    def state_dict(self) -> dict:
        """For a round trip in one process; ``start`` zeroes it (--resume)."""
        return {"state": self.hidden.clone(), "episode_start": torch.from_numpy(self.episode_start.copy())}

    def load_state_dict(self, state: dict) -> None:
        self.hidden = state["state"].clone()
        self.episode_start = state["episode_start"].numpy().copy()
