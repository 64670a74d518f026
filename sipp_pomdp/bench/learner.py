"""`sipp-pomdp bench learner`: the learner's networks against this machine's own peak, without envs.

The envs' frames are cheap (README "Performance"), so the learner sets the pace. This
benchmark says how close it runs to the CPU's limit. Observations are random uint8 arrays
of the real shapes; for each network it prints

- the FLOPs per live step, counted from the modules (2 x the multiply-adds of every
  convolution, linear layer and recurrent cell): one forward in collection, then
  ``ppo.epochs`` forwards and backwards in the update (a backward is twice a forward,
  except conv1's, which needs no input gradient: once);
- the achieved GFLOPS of the collection forward (a batch of ``num_envs``) and of one update
  minibatch (forward, backward, gradient clipping and the fused Adam step; the FLOPs counted
  are the forward's and backward's);
- the learner's own limit in live steps/s: 1 / (collection forward / num_envs + epochs x
  minibatch update / minibatch size), what training would reach with envs that cost nothing;

beside the practical peak measured in the same run on the same torch threads: a large fp32
matmul, and bf16 where the CPU has AMX/AVX512-BF16 (or CUDA has it). ``--levers`` adds
variants of the actor-critic, measured round-robin with its baseline (read the ratios):
``s2d`` (conv1 as a space-to-depth convolution), ``no-reuse`` (a fresh float input per
minibatch), ``index`` (the minibatch gathered by ``obs[idx]``, not ActorCritic.take),
``contiguous`` (NCHW instead of channels_last), ``threads`` (1 and 2 torch threads), ``compile``
(torch.compile of the trunk, inductor; its compile time reported); and ``cell``, a variant of the
recurrent core whose sequences step the cell, the input projection not hoisted out of the loop.
Times are medians of ``--repeats``. ``--malloc keep`` keeps glibc's freed heap instead of
trimming it (sipp_pomdp.agent.heap; PPO does not, yet): a setting of the whole process, so it
is compared with ``--malloc default`` across runs, alternated (docs/learner_speed.md).
"""

from __future__ import annotations

import json
import math
import os
import statistics
import sys
import time
from dataclasses import dataclass, field
from pathlib import Path
from typing import Callable

import torch
from torch import nn

from sipp_pomdp.agent.config import AgentConfig
from sipp_pomdp.agent.heap import keep_freed_memory
from sipp_pomdp.agent.memory import RecurrentCore
from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.agent.precision import cpu_bf16_flags, cuda_bf16, resolve
from sipp_pomdp.cores import auto_threads
from sipp_pomdp.files import atomic_write
from sipp_pomdp.run.config import resolve_config

OBS_SHAPE = (4, 84, 84, 3)  # the arenas' frame stacks
NUM_ACTIONS = 9             # the arenas' Discrete(9)
LEVERS = ("s2d", "no-reuse", "index", "contiguous", "threads", "compile", "cell")
#: each agent's networks among the rows: its learner's limit is 1 / the sum of their seconds per live step
AGENTS = {"ppo": ("actor-critic",), "rnd": ("actor-critic", "rnd target", "rnd predictor"),
          "ppo_gru": ("actor-critic", "core gru")}


# --------------------------------------------------------------------------- FLOPs


def layer_macs(module: nn.Module, *inputs) -> list[tuple[str, int]]:
    """(name, multiply-adds per sample) of every convolution, linear layer and RNN cell that one
    forward of ``module`` on a batch of one runs, in order."""
    found: list[tuple[str, int]] = []

    def hook(name):
        def count(layer, args, out):
            if isinstance(layer, nn.Conv2d):
                per_out = layer.in_channels // layer.groups * math.prod(layer.kernel_size)
                found.append((name, out[0].numel() * per_out))
            elif isinstance(layer, nn.Linear):
                found.append((name, layer.in_features * layer.out_features))
            else:  # GRUCell: 3 gates, LSTMCell: 4, each over input and hidden
                gates = 3 if isinstance(layer, nn.GRUCell) else 4
                found.append((name, gates * layer.hidden_size * (layer.input_size + layer.hidden_size)))
        return count

    handles = [m.register_forward_hook(hook(n)) for n, m in module.named_modules()
               if isinstance(m, (nn.Conv2d, nn.Linear, nn.GRUCell, nn.LSTMCell))]
    try:
        with torch.no_grad():
            module(*inputs)
    finally:
        for h in handles:
            h.remove()
    return found


def flops(macs: list[tuple[str, int]], first_needs_input_grad: bool) -> tuple[int, int]:
    """-> (forward, backward) FLOPs per sample: a backward is twice a forward (input and weight
    gradients), the first layer's once where its input needs no gradient (the pixels)."""
    forward = 2 * sum(m for _, m in macs)
    backward = 2 * forward - (0 if first_needs_input_grad or not macs else 2 * macs[0][1])
    return forward, backward


# --------------------------------------------------------------------------- timing


def sync(device: torch.device) -> None:
    if device.type == "cuda":
        torch.cuda.synchronize(device)


def timed(fn: Callable[[], object], device: torch.device) -> float:
    sync(device)
    start = time.perf_counter()
    fn()
    sync(device)
    return time.perf_counter() - start


def matmul_peak(dtype: torch.dtype, device: torch.device, repeats: int, n: int = 2048) -> float:
    """GFLOPS of an n x n matmul in ``dtype``, median of ``repeats`` (after one warm-up)."""
    a = torch.randn(n, n, device=device).to(dtype)
    b = torch.randn(n, n, device=device).to(dtype)
    out = torch.empty(n, n, device=device, dtype=dtype)
    timed(lambda: torch.mm(a, b, out=out), device)
    seconds = statistics.median(timed(lambda: torch.mm(a, b, out=out), device) for _ in range(repeats))
    return 2 * n ** 3 / seconds / 1e9


# --------------------------------------------------------------------------- the networks' work


@dataclass
class Work:
    """One network's two timed steps and what they compute: ``collect()`` runs the collection's
    forward of ``num_envs`` samples, ``update()`` one minibatch of ``minibatch`` samples."""

    name: str
    collect: Callable[[], object]
    update: Callable[[], object] | None
    forward_flops: int               # per sample
    backward_flops: int              # per sample (0: never trained)
    passes: float                    # update passes per live step: epochs (x update_proportion for RND)
    minibatch: int
    threads: int | None = None       # torch threads while timed (None: the run's)
    collect_s: list[float] = field(default_factory=list)
    update_s: list[float] = field(default_factory=list)
    setup_s: float = 0.0             # what building it took (compile's time is its first calls)


def adam_step(loss: torch.Tensor, params: list[nn.Parameter], optimizer: torch.optim.Optimizer) -> None:
    """The update's tail as PPO runs it: backward, gradient clipping, fused Adam."""
    optimizer.zero_grad(set_to_none=True)
    loss.backward()
    torch.nn.utils.clip_grad_norm_(params, 0.5)
    optimizer.step()


def adam(params) -> torch.optim.Optimizer:
    return torch.optim.Adam(params, lr=1e-4, fused=True)


def trunk_work(name: str, device: torch.device, precision: str, num_envs: int, minibatch: int, epochs: int,
               space_to_depth: bool = False, reuse_input: bool = True, channels_last: bool | None = None,
               compile_trunk: bool = False, threads: int | None = None, take: bool = True) -> Work:
    """The actor-critic (trunk and heads) as PPO uses it: collection on frame stacks, the update
    on minibatches gathered from an arranged rollout."""
    model = ActorCritic(OBS_SHAPE, NUM_ACTIONS, precision=precision, space_to_depth=space_to_depth,
                        channels_last=device.type == "cpu" if channels_last is None else channels_last).to(device)
    model.reuse_input = reuse_input
    stacks = torch.randint(0, 256, (num_envs,) + OBS_SHAPE, dtype=torch.uint8)
    rollout = model.arrange(torch.randint(0, 256, (minibatch * 2,) + OBS_SHAPE, dtype=torch.uint8))
    macs = layer_macs(model, model.arrange(stacks[:1]), True)
    forward, backward = flops(macs, first_needs_input_grad=False)
    params = list(model.parameters())
    optimizer = adam(params)
    if compile_trunk:
        model.trunk = torch.compile(model.trunk)

    @torch.inference_mode()
    def collect():
        return model(stacks)

    def update():
        idx = torch.randperm(rollout.shape[0], device=device)[:minibatch]
        logits, value, _ = model(model.take(rollout, idx) if take else rollout[idx], arranged=True)
        loss = torch.logsumexp(logits, dim=1).mean() + value.square().mean()
        adam_step(loss, params, optimizer)

    work = Work(name, collect, update, forward, backward, epochs, minibatch, threads)
    if compile_trunk:  # its first calls compile (forward for inference, forward and backward for the update)
        work.setup_s = timed(collect, device) + timed(update, device)
    return work


def rnd_work(device: torch.device, precision: str, num_envs: int, minibatch: int, epochs: int,
             rnd_cfg) -> list[Work]:
    """RND's target and predictor: both forward on the collection's next frames (the intrinsic
    reward), then in the update the predictor trains on ``update_proportion`` of each minibatch
    against the target's forward."""
    from sipp_pomdp.agent.rnd import RND  # here: its module imports the networks', as this one does

    rnd = RND(3, rnd_cfg.feature_dim).to(device)
    rnd.precision = precision
    frames = torch.randint(0, 256, (num_envs, 3, 84, 84), dtype=torch.uint8, device=device)
    chosen = max(1, round(minibatch * rnd_cfg.update_proportion))
    batch = torch.randint(0, 256, (chosen, 3, 84, 84), dtype=torch.uint8, device=device)
    x1 = rnd.normalize(frames[:1])
    params = list(rnd.predictor.parameters())
    optimizer = adam(params)
    passes = epochs * rnd_cfg.update_proportion

    def target_collect():
        with torch.no_grad():
            return rnd._features(rnd.target, rnd.normalize(frames))

    def target_update():
        with torch.no_grad():
            return rnd._features(rnd.target, rnd.normalize(batch))

    def predictor_collect():
        with torch.no_grad():
            return rnd._features(rnd.predictor, rnd.normalize(frames))

    target_out = target_update()

    def predictor_update():
        error = (rnd._features(rnd.predictor, rnd.normalize(batch)) - target_out).pow(2).mean()
        adam_step(error, params, optimizer)

    t_forward, _ = flops(layer_macs(rnd.target, x1), False)
    p_forward, p_backward = flops(layer_macs(rnd.predictor, x1), False)
    return [Work("rnd target", target_collect, target_update, t_forward, 0, passes, chosen),
            Work("rnd predictor", predictor_collect, predictor_update, p_forward, p_backward, passes, chosen)]


def core_work(device: torch.device, num_envs: int, n_steps: int, minibatches: int, epochs: int,
              kind: str = "gru", hoist: bool = True, name: str | None = None) -> Work:
    """The recurrent core on the trunk's 512 features: one step of ``num_envs`` in collection,
    the update's sequences (L steps of m slots, as sequence_minibatches cuts them) with the
    features needing gradients (the trunk trains through the core)."""
    from sipp_pomdp.agent.memory import sequence_minibatches

    core = RecurrentCore(kind).to(device)
    core.hoist = hoist
    length, m = sequence_minibatches(n_steps, num_envs, minibatches)[0].shape
    hidden = core.zeros(num_envs, device)
    features = torch.randn(num_envs, core.features, device=device)
    seq = torch.randn(length, m, core.features, device=device)
    stored = torch.zeros(length, m, core.hidden_size, device=device)
    starts = torch.zeros(length, m, dtype=torch.bool, device=device)
    params = list(core.parameters())
    optimizer = adam(params)

    @torch.inference_mode()
    def collect():
        return core.step(features, hidden)

    def update():
        x = seq.clone().requires_grad_(True)
        adam_step(core.sequence(x, stored, starts).square().mean(), params, optimizer)

    forward, backward = flops(layer_macs(core.cell, features[:1], hidden[:1]), first_needs_input_grad=True)
    return Work(name or f"core {kind}", collect, update, forward, backward, epochs, length * m)


# --------------------------------------------------------------------------- the run


def per_live_step(work: Work) -> int:
    return work.forward_flops + round(work.passes * (work.forward_flops + work.backward_flops))


def summary(work: Work, num_envs: int) -> dict:
    """A work's medians -> the printed and saved figures."""
    collect = statistics.median(work.collect_s)
    update = statistics.median(work.update_s)
    update_flops = work.minibatch * (work.forward_flops + work.backward_flops)
    seconds_per_live_step = collect / num_envs + work.passes * update / work.minibatch
    return {"flops_per_live_step": per_live_step(work), "forward_flops": work.forward_flops,
            "backward_flops": work.backward_flops, "collect_ms": 1e3 * collect,
            "collect_gflops": num_envs * work.forward_flops / collect / 1e9,
            "update_ms": 1e3 * update, "update_gflops": update_flops / update / 1e9,
            "minibatch": work.minibatch, "live_steps_per_s": 1 / seconds_per_live_step,
            "threads": work.threads, "setup_s": work.setup_s}


def lever_works(levers: list[str], device, precision, num_envs, minibatch, epochs, threads) -> list[Work]:
    """The actor-critic's variants for ``levers`` (each beside the baseline ``actor-critic``)."""
    build = lambda name, **kw: trunk_work(name, device, precision, num_envs, minibatch, epochs, **kw)  # noqa: E731
    works = []
    for lever in levers:
        if lever == "s2d":
            works.append(build("ac conv1 s2d", space_to_depth=True))
        elif lever == "no-reuse":
            works.append(build("ac fresh input", reuse_input=False))
        elif lever == "index":
            works.append(build("ac obs[idx]", take=False))
        elif lever == "contiguous":
            works.append(build("ac NCHW", channels_last=False))
        elif lever == "threads":
            works += [build(f"ac {n} thread(s)", threads=n) for n in (1, 2) if n != threads]
        elif lever == "compile":
            try:
                works.append(build("ac compiled", compile_trunk=True))
            except Exception as error:  # noqa: BLE001 - no compiler, an inductor bug: say so and go on
                print(f"  compile: unavailable here: {type(error).__name__}: {str(error)[:300]}", flush=True)
    return works


def run(preset: str = "ppo", num_envs: int | None = None, repeats: int = 7, threads: int = 0, device: str = "cpu",
        precision: str = "auto", levers: list[str] | tuple[str, ...] = (), json_path: str | None = None,
        malloc: str = "default") -> int:
    """The learner benchmark; results also to the JSON file ``json_path``."""
    for lever in levers:
        if lever not in LEVERS:
            print(f"bench learner: error: unknown lever {lever!r}; expected some of {', '.join(LEVERS)}",
                  file=sys.stderr)
            return 2
    if device.startswith("cuda") and not torch.cuda.is_available():
        print(f"bench learner: error: --device {device}: CUDA is not available here", file=sys.stderr)
        return 2
    dev = torch.device(device)
    kept = malloc == "keep" and keep_freed_memory()
    threads = threads or auto_threads()
    torch.set_num_threads(threads)
    precision, why = resolve(precision, device)
    config = resolve_config(preset, "arena", "goal", 0, num_envs=num_envs)
    num_envs = config["num_envs"]
    agent = AgentConfig.from_dict(config["agent"])
    ppo, rnd_cfg = agent.ppo, AgentConfig.from_dict(resolve_config("rnd", "arena", "goal", 0)["agent"]).rnd
    batch = ppo.n_steps * num_envs
    minibatch = -(-batch // ppo.minibatches)
    torch.manual_seed(0)
    works = [trunk_work("actor-critic", dev, precision, num_envs, minibatch, ppo.epochs)]
    works += rnd_work(dev, precision, num_envs, minibatch, ppo.epochs, rnd_cfg)
    works.append(core_work(dev, num_envs, ppo.n_steps, ppo.minibatches, ppo.epochs))
    works += lever_works(list(levers), dev, precision, num_envs, minibatch, ppo.epochs, threads)
    if "cell" in levers:
        works.append(core_work(dev, num_envs, ppo.n_steps, ppo.minibatches, ppo.epochs, hoist=False,
                               name="gru per-step cell"))
    name = torch.cuda.get_device_name(dev) if dev.type == "cuda" else "CPU"
    print(f"bench learner: device {device} ({name}), preset {preset}: {num_envs} envs x {ppo.n_steps} steps, "
          f"{ppo.epochs} epochs x {ppo.minibatches} minibatches of {minibatch}; {precision} ({why}); torch "
          f"{torch.__version__}, {threads} thread(s), CPU {torch.backends.cpu.get_cpu_capability()} "
          f"(bf16 flags: {', '.join(cpu_bf16_flags()) or 'none'}); load average {os.getloadavg()[0]:.1f} on "
          f"{os.cpu_count()} cores; medians of {repeats}; glibc heap {'kept' if kept else 'trimmed (default)'}",
          flush=True)

    peak = {"fp32": matmul_peak(torch.float32, dev, repeats)}
    if (cuda_bf16(dev) if dev.type == "cuda" else bool(cpu_bf16_flags())):
        peak["bf16"] = matmul_peak(torch.bfloat16, dev, repeats)
    for work in works:  # warm-up, not timed
        with_threads(work, threads, lambda: (work.collect(), work.update()))
    for _ in range(repeats):  # round-robin: the machine's drift hits every row alike
        for work in works:
            with_threads(work, threads, lambda: (work.collect_s.append(timed(work.collect, dev)),
                                                 work.update_s.append(timed(work.update, dev))))
    peak["fp32_after"] = matmul_peak(torch.float32, dev, repeats)  # drift over the run, as seen by the peak
    torch.set_num_threads(threads)
    results = {work.name: summary(work, num_envs) for work in works}
    agents = {agent: 1 / sum(1 / results[n]["live_steps_per_s"] for n in names) for agent, names in AGENTS.items()}
    print_table(results, peak, precision, num_envs)
    print("  the learner's limit per agent (its networks together, envs free): "
          + ", ".join(f"{agent} {steps:.0f}" for agent, steps in agents.items()) + " live steps/s")
    if json_path:
        atomic_write(Path(json_path), json.dumps({
            "device": device, "preset": preset, "precision": precision, "threads": threads, "num_envs": num_envs,
            "minibatch": minibatch, "epochs": ppo.epochs, "repeats": repeats, "heap_kept": kept, "peak_gflops": peak,
            "results": results, "agents_live_steps_per_s": agents}, indent=2) + "\n")
    return 0


def with_threads(work: Work, threads: int, fn: Callable[[], object]) -> None:
    """Run ``fn`` on the work's own torch threads, if it has them."""
    torch.set_num_threads(work.threads or threads)
    fn()


def print_table(results: dict[str, dict], peak: dict[str, float], precision: str, num_envs: int) -> None:
    peak_text = ", ".join(f"{k} {v:.1f}" for k, v in peak.items())
    print(f"  peak (2048x2048 matmul, GFLOPS): {peak_text}")
    # the better of the two fp32 peaks (before and after the rows): the machine's own limit as it ran
    base = peak["bf16"] if precision == "bf16" and "bf16" in peak else max(peak["fp32"], peak["fp32_after"])
    print(f"  {'network':18s} {'MFLOP/live step':>15s} {'collect ms':>10s} {'GFLOPS':>7s} {'update ms':>9s} "
          f"{'GFLOPS':>7s} {'% peak':>6s} {'live steps/s':>12s}")
    for name, r in results.items():
        extra = f"  (compile {r['setup_s']:.1f} s)" if r["setup_s"] else ""
        print(f"  {name:18s} {r['flops_per_live_step'] / 1e6:15.1f} {r['collect_ms']:10.2f} {r['collect_gflops']:7.1f} "
              f"{r['update_ms']:9.1f} {r['update_gflops']:7.1f} {100 * r['update_gflops'] / base:6.0f} "
              f"{r['live_steps_per_s']:12.0f}{extra}")
    print(f"  (collect: a forward of {num_envs}; update: one minibatch's forward, backward and Adam step; "
          f"live steps/s: the learner's limit for that network alone, envs free)")
    if "actor-critic" in results:
        ac = results["actor-critic"]
        for name, r in results.items():
            if name.startswith("ac "):
                print(f"  lever {name[3:]:14s}: collect {ac['collect_ms'] / r['collect_ms']:.2f}x, "
                      f"update {ac['update_ms'] / r['update_ms']:.2f}x the baseline's speed")
    if "core gru" in results and "gru per-step cell" in results:
        ratio = results["gru per-step cell"]["update_ms"] / results["core gru"]["update_ms"]
        print(f"  lever gru hoisted input projection: update {ratio:.2f}x the per-step cell's speed")
