"""train.precision: what `auto` picks, and that one PPO update in bf16 matches fp32."""

import copy

import pytest
import torch

from sipp_pomdp.agent import precision
from sipp_pomdp.agent.config import ConfigError
from sipp_pomdp.agent.ppo import PPO
from sipp_pomdp.run.config import resolve_config, with_precision
from sipp_pomdp.vector.slots import make_slots
from toy_env import make_stacked


def test_auto_picks_bf16_only_where_the_hardware_has_it(monkeypatch):
    monkeypatch.setattr(precision, "cpu_bf16_flags", lambda: ("amx_bf16",))
    assert precision.resolve("auto", "cpu")[0] == "bf16"
    monkeypatch.setattr(precision, "cpu_bf16_flags", lambda: ())
    assert precision.resolve("auto", "cpu")[0] == "fp32"
    assert precision.resolve("bf16", "cpu") == ("bf16", "as configured")
    with pytest.raises(ValueError, match="train.precision"):
        precision.resolve("fp16", "cpu")


@pytest.mark.parametrize("device", ["cuda", "cuda:0"])
def test_auto_picks_bf16_on_cuda_only_where_the_device_has_it(monkeypatch, device):
    asked = []

    def is_bf16_supported(including_emulation=True):
        asked.append(including_emulation)
        return native

    monkeypatch.setattr(torch.cuda, "is_bf16_supported", is_bf16_supported)
    monkeypatch.setattr(torch.cuda, "is_available", lambda: False)  # no torch.cuda.device() to enter here
    monkeypatch.setattr(precision, "cpu_bf16_flags", lambda: ("amx_bf16",))  # the host CPU does not count
    native = False  # e.g. a V100 or T4 (compute capability 7.x): bf16 only emulated
    chosen, why = precision.resolve("auto", device)
    assert chosen == "fp32" and "no native bf16" in why
    native = True  # an A100 or H100
    assert precision.resolve("auto", device) == ("bf16", "auto: the CUDA device has bf16")
    assert asked == [False, False]  # emulated bf16 is not bf16 support
    assert precision.resolve("fp32", device) == ("fp32", "as configured")


def test_a_run_records_a_concrete_precision_and_old_configs_stay_fp32():
    config = resolve_config("ppo", "arena", "goal", 0)
    assert config["train"]["precision"] == "auto"
    resolved, why = with_precision(config, "cpu")
    assert resolved["train"]["precision"] in ("fp32", "bf16") and why.startswith("auto")
    legacy = copy.deepcopy(config)
    del legacy["train"]["precision"]  # a config.yaml written before train.precision existed
    assert with_precision(legacy, "cpu")[0]["train"]["precision"] == "fp32"
    with pytest.raises(ConfigError, match="train.precision"):
        resolve_config("ppo", "arena", "goal", 0, sets=["train.precision=half"])


def test_one_update_in_bf16_gives_the_losses_of_fp32():
    """From the same weights, optimiser state, rollout and minibatch order, bf16 autocast of the
    trunk changes the losses by little: the heads and the losses stay fp32, and bf16 keeps 8 bits
    of mantissa. Tolerances at about 10x the largest differences measured over seeds 0-4 on an
    AVX2 EPYC: 1e-2 relative or 2e-5 absolute on the loss terms (value loss 9.3e-4 relative,
    policy loss 1.8e-6 and loss 2.8e-6 absolute), 2e-6 absolute on the entropy (1.2e-7; about
    2.2 for 9 near-uniform actions), cosine of the weight updates above 0.9 (1 - cosine 8.3e-3)."""
    torch.manual_seed(0)
    cfg = resolve_config("ppo", "arena", "goal", 0, sets=["ppo.n_steps=32", "ppo.epochs=1", "ppo.minibatches=2"])
    ppo = PPO(make_slots([lambda: make_stacked(goal=3, max_steps=10)] * 2), cfg["agent"], seed=0)
    ppo.start([0, 1])
    ppo.collect()
    ppo.compute_advantages()
    start = copy.deepcopy(ppo.state_dict())
    results, steps = {}, {}
    for mode in ("fp32", "bf16"):
        ppo.load_state_dict(copy.deepcopy(start))  # also restores torch's RNG: the same minibatches
        ppo.model.precision = mode
        results[mode] = ppo.update()
        steps[mode] = torch.cat([(w - start["model"][k]).flatten() for k, w in ppo.model.state_dict().items()])
    fp32, bf16 = results["fp32"], results["bf16"]
    for key in ("loss", "policy_loss", "value_loss"):
        assert bf16[key] == pytest.approx(fp32[key], rel=1e-2, abs=2e-5), key
    assert bf16["entropy"] == pytest.approx(fp32["entropy"], abs=2e-6)
    # and the two updates move the weights the same way
    cosine = torch.nn.functional.cosine_similarity(steps["fp32"], steps["bf16"], dim=0).item()
    print(f"cosine of the fp32 and bf16 weight updates: {cosine:.3f}")
    assert cosine > 0.9
