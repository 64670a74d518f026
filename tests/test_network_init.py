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
        # Pinned on the AMX Xeon, rounded to 6 decimals (at most 5e-7 off). The orthogonal init
        # is a QR decomposition whose last bits depend on the CPU's LAPACK kernels: on an AVX2
        # EPYC the sums differed by up to 2.6e-8 of the tensor's absolute sum beyond that
        # rounding (1.6e-5 of 578 on rnd_gray's predictor.9, 3.5e-4 of 32,000 on rnd_rgb's
        # predictor.7). Another init moves a sum by about sqrt(numel) x its std, far more.
        tol = 1e-6 + 3e-7 * pinned[key]["abs_sum"]
        assert float(value.double().sum()) == pytest.approx(pinned[key]["sum"], rel=0, abs=tol), key
        assert float(value.double().abs().sum()) == pytest.approx(pinned[key]["abs_sum"], rel=0, abs=tol), key
