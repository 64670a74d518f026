"""What bf16 gains on this machine: one Adam step of the arena actor-critic (12-channel Nature
CNN, channels_last, fused Adam) on a minibatch of 147 arranged uint8 stacks (1024 / 7, the
preset's minibatch), in fp32 and under bf16 autocast, as PPO's update runs it.

    python benchmarks/precision_step.py [--batch 147] [--steps 20] [--rounds 5] [--threads N]

The precisions alternate round by round (drift on a shared machine hits both alike); the
median step of each is printed, then bf16's speed-up. The first line names the machine.
"""

from __future__ import annotations

import argparse
import statistics
import subprocess
import sys
import time
from pathlib import Path

import torch

from sipp_pomdp.agent.networks import ActorCritic
from sipp_pomdp.cores import auto_threads


def adam_step(model: ActorCritic, optimizer: torch.optim.Optimizer, batch: torch.Tensor, actions: torch.Tensor) -> None:
    logits, values, _ = model(batch, arranged=True)
    loss = -torch.log_softmax(logits, -1).gather(1, actions[:, None]).mean() + values.pow(2).mean()
    optimizer.zero_grad(set_to_none=True)
    loss.backward()
    optimizer.step()


def main(argv: list[str] | None = None) -> int:
    parser = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    parser.add_argument("--batch", type=int, default=147)
    parser.add_argument("--steps", type=int, default=20, help="timed steps per precision per round")
    parser.add_argument("--rounds", type=int, default=5)
    parser.add_argument("--threads", type=int, default=0, help="torch threads (0: the cores this process may use)")
    args = parser.parse_args(argv)
    torch.set_num_threads(args.threads or auto_threads())
    info = Path(__file__).resolve().parents[1] / "scripts" / "machine_info.py"
    subprocess.run([sys.executable, str(info), "--no-gl"], check=False)
    torch.manual_seed(0)
    obs = torch.randint(0, 256, (args.batch, 4, 84, 84, 3), dtype=torch.uint8)
    actions = torch.randint(0, 9, (args.batch,))
    models = {}
    for precision in ("fp32", "bf16"):
        torch.manual_seed(0)
        model = ActorCritic((4, 84, 84, 3), 9, precision=precision)
        models[precision] = (model, torch.optim.Adam(model.parameters(), lr=1e-4, fused=True), model.arrange(obs))
        for _ in range(3):  # warm-up: oneDNN builds its kernels on the first calls
            adam_step(model, models[precision][1], models[precision][2], actions)
    times = {p: [] for p in models}
    for _ in range(args.rounds):
        for precision, (model, optimizer, batch) in models.items():
            for _ in range(args.steps):
                start = time.perf_counter()
                adam_step(model, optimizer, batch, actions)
                times[precision].append(time.perf_counter() - start)
    median = {p: 1000 * statistics.median(t) for p, t in times.items()}
    print(f"one Adam step, minibatch {args.batch}, {torch.get_num_threads()} thread(s), median of "
          f"{args.rounds} x {args.steps}: fp32 {median['fp32']:.1f} ms, bf16 {median['bf16']:.1f} ms, "
          f"bf16 {median['fp32'] / median['bf16']:.2f}x fp32")
    return 0


if __name__ == "__main__":
    sys.exit(main())
