"""The learner's speed levers keep the function (issue 24, docs/learner_speed.md): conv1 as a
space-to-depth convolution gives nn.Conv2d's outputs and gradients and loads its checkpoints,
the reused float input buffer gives the same update as fresh tensors, and ActorCritic.take
gathers what indexing does; the recurrent core's hoisted input projection gives the cell's steps."""

from __future__ import annotations

import json

import pytest
import torch

from sipp_pomdp.agent import networks
from sipp_pomdp.agent.memory import RecurrentCore
from sipp_pomdp.agent.networks import ActorCritic, SpaceToDepthConv
from sipp_pomdp.bench.learner import flops, layer_macs

# Measured on the 2-vCPU AVX2 EPYC: outputs and gradients differ from nn.Conv2d's by at most
# 3e-6 of the tensor's largest magnitude (conv1's output 4.1e-6 of 2.96, its weight gradient
# 1.1e-7 of 0.039): the same sums in another order. About 100x that, for AVX-512/AMX kernels.
REL_TOL = 3e-4


def _rel(a: torch.Tensor, b: torch.Tensor) -> float:
    return float((a - b).abs().max() / b.abs().max())


def _stacks(n: int, seed: int = 0) -> torch.Tensor:
    return torch.randint(0, 256, (n, 4, 84, 84, 3), dtype=torch.uint8, generator=torch.Generator().manual_seed(seed))


@pytest.mark.parametrize("channels_last", [True, False])
def test_space_to_depth_conv1_gives_the_plain_layers_outputs_and_weight_gradients(channels_last):
    torch.manual_seed(0)
    plain = torch.nn.Conv2d(12, 32, 8, stride=4)
    blocked = SpaceToDepthConv(12, 32, 8, stride=4)
    blocked.load_state_dict(plain.state_dict())
    x = torch.rand(6, 12, 84, 84)
    if channels_last:
        x = x.contiguous(memory_format=torch.channels_last)
    outs = []
    for layer in (plain, blocked):
        out = layer(x)
        (out.relu() * torch.linspace(-1, 1, out.numel()).reshape(out.shape)).sum().backward()
        outs.append(out.detach())
    assert outs[1].shape == outs[0].shape == (6, 32, 20, 20)
    assert _rel(outs[1], outs[0]) < REL_TOL
    assert _rel(blocked.weight.grad, plain.weight.grad) < REL_TOL
    assert _rel(blocked.bias.grad, plain.bias.grad) < REL_TOL


def test_a_checkpoint_of_the_plain_conv1_loads_into_space_to_depth_and_evaluates_the_same():
    torch.manual_seed(1)
    old = ActorCritic((4, 84, 84, 3), 9, intrinsic_value=True, space_to_depth=False)
    state = old.state_dict()  # what a checkpoint written before the change holds
    new = ActorCritic((4, 84, 84, 3), 9, intrinsic_value=True, space_to_depth=True)
    assert {k: v.shape for k, v in new.state_dict().items()} == {k: v.shape for k, v in state.items()}
    new.load_state_dict(state)
    obs = _stacks(5)
    with torch.no_grad():
        for a, b in zip(new(obs), old(obs)):
            assert _rel(a, b) < REL_TOL


def _one_update_gradients(model: ActorCritic, obs: torch.Tensor) -> list[torch.Tensor]:
    logits, value, _ = model(obs, arranged=True)
    (logits.logsumexp(1).mean() + value.square().mean()).backward()
    return [p.grad.clone() for p in model.parameters()]


def test_the_reused_input_buffer_gives_the_gradients_of_fresh_inputs(monkeypatch):
    monkeypatch.setattr(networks, "REUSE_INPUT_BYTES", 1)  # every input through the buffer
    torch.manual_seed(2)
    model = ActorCritic((4, 84, 84, 3), 9)
    obs = model.arrange(_stacks(6))
    grads = {}
    for reuse in (False, True):
        model.reuse_input = reuse
        for batch in (obs[:4], obs[1:6]):  # a second, larger minibatch regrows the buffer
            model.zero_grad(set_to_none=True)
            grads[reuse, batch.shape[0]] = _one_update_gradients(model, batch)
    assert model._input_buffer is not None and model._input_buffer.numel() == obs[1:6].numel()
    for key in ((True, 4), (True, 5)):
        for a, b in zip(grads[key], grads[False, key[1]]):
            assert torch.equal(a, b)


def test_a_backward_through_an_overwritten_input_buffer_raises_instead_of_a_wrong_gradient(monkeypatch):
    monkeypatch.setattr(networks, "REUSE_INPUT_BYTES", 1)
    model = ActorCritic((4, 84, 84, 3), 9)
    obs = model.arrange(_stacks(4))
    first, _, _ = model(obs[:2], arranged=True)
    model(obs[2:], arranged=True)  # overwrites the buffer the first graph saved
    with pytest.raises(RuntimeError, match="modified by an inplace operation"):
        first.sum().backward()


@pytest.mark.parametrize("channels_last", [True, False])
def test_take_gathers_what_indexing_gathers_in_the_same_layout(channels_last):
    model = ActorCritic((4, 84, 84, 3), 9, channels_last=channels_last)
    obs = model.arrange(_stacks(10))
    idx = torch.tensor([7, 2, 2, 9, 0])
    taken = model.take(obs, idx)
    assert torch.equal(taken, obs[idx])
    assert taken.is_contiguous(memory_format=torch.channels_last if channels_last else torch.contiguous_format)


def test_flop_count_of_the_nature_cnn_is_the_analytic_one():
    model = ActorCritic((4, 84, 84, 3), 9)
    macs = dict(layer_macs(model, model.arrange(_stacks(1)), True))
    assert macs["trunk.0"] == 20 * 20 * 32 * 12 * 8 * 8
    assert macs["trunk.2"] == 9 * 9 * 64 * 32 * 4 * 4
    assert macs["trunk.4"] == 7 * 7 * 64 * 64 * 3 * 3
    assert macs["trunk.7"] == 3136 * 512
    forward, backward = flops(list(macs.items()), first_needs_input_grad=False)
    assert backward == 2 * forward - 2 * macs["trunk.0"]


@pytest.mark.parametrize("kind", ["gru", "lstm"])
def test_the_cores_hoisted_input_projection_gives_the_per_step_cells_outputs_and_gradients(kind):
    # measured: at most 1.2e-6 of the largest magnitude apart (AVX2 EPYC); 100x margin
    torch.manual_seed(3)
    core = RecurrentCore(kind)
    x = torch.randn(16, 3, 512, requires_grad=True)
    stored = 0.3 * torch.randn(16, 3, core.hidden_size)
    starts = torch.rand(16, 3) < 0.2
    results = {}
    for hoist in (False, True):
        core.hoist = hoist
        core.zero_grad(set_to_none=True)
        x.grad = None
        out = core.sequence(x, stored, starts)
        (out * torch.linspace(-1, 1, out.numel()).reshape(out.shape)).sum().backward()
        results[hoist] = [out.detach(), x.grad.clone()] + [p.grad.clone() for p in core.parameters()]
    for a, b in zip(results[True], results[False]):
        assert _rel(a, b) < 1e-4


def test_bench_learner_runs_every_row_and_lever_at_a_toy_size(tmp_path):
    from sipp_pomdp.bench import learner

    out = tmp_path / "learner.json"
    assert learner.run(num_envs=2, repeats=1, threads=1, precision="fp32", json_path=str(out),
                       levers=["s2d", "no-reuse", "index", "contiguous", "cell"]) == 0
    results = json.loads(out.read_text())
    assert set(results["results"]) == {"actor-critic", "rnd target", "rnd predictor", "core gru", "ac conv1 s2d",
                                       "ac fresh input", "ac obs[idx]", "ac NCHW", "gru per-step cell"}
    assert all(r["update_gflops"] > 0 and r["live_steps_per_s"] > 0 for r in results["results"].values())
    # forward 31,803,392 FLOPs, backward 43,945,984 (conv1 without its input gradient): f + 4 (f + b)
    assert results["results"]["actor-critic"]["flops_per_live_step"] == 334_800_896
    assert learner.run(levers=["nope"]) == 2
