"""Old checkpoints load: the networks' state_dict keys, shapes and seeded initial values are those
of the code before the actor-critic and RND shared one Nature CNN (tests/data/network_init.yaml)."""

from __future__ import annotations

from pathlib import Path

import pytest
import torch
import yaml

from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.agent.rnd import RND

BUILD = {
    "actor_critic_rgb_int": (0, lambda: ActorCritic((4, 84, 84, 3), 7, intrinsic_value=True)),
    "actor_critic_gray": (1, lambda: ActorCritic((4, 84, 84), 18)),
    "rnd_rgb": (2, lambda: RND(3, 512)),
    "rnd_gray": (3, lambda: RND(1, 64)),
}


@pytest.mark.parametrize("name", sorted(BUILD))
def test_state_dict_keys_shapes_and_seeded_init_are_unchanged(name):
    pinned = yaml.safe_load((Path(__file__).parent / "data" / "network_init.yaml").read_text())[name]
    seed, build = BUILD[name]
    torch.manual_seed(seed)
    state = build().state_dict()
    assert list(state) == list(pinned)
    for key, value in state.items():
        assert list(value.shape) == pinned[key]["shape"], key
        assert float(value.double().sum()) == pytest.approx(pinned[key]["sum"], abs=1e-4), key
        assert float(value.double().abs().sum()) == pytest.approx(pinned[key]["abs_sum"], rel=1e-6, abs=1e-4), key
