"""`train.precision`: fp32, or bf16 autocast for the CNN trunks where the hardware has it.

Under ``bf16`` the convolutions and the trunk's linear layer run in bfloat16
(torch autocast); parameters, optimiser state, the heads (logits and values)
and every loss stay float32, so log-probabilities and ratios keep fp32
resolution. ``auto`` picks bf16 where it pays: a CPU with AMX-BF16 or
AVX512-BF16 (one Adam step of the arena CNN 2.2x faster, DESIGN.md), or a CUDA
device that runs bf16 natively (``torch.cuda.is_bf16_supported``: compute
capability 8.0 and up, or ROCm); fp32 elsewhere: on an AVX2-only CPU torch has
no oneDNN bf16 convolution and falls back to a slow one (one Adam step 9x
slower than fp32 on a 2-core AMD EPYC, docs/performance.md), and a pre-Ampere
GPU only emulates bf16.
"""

from __future__ import annotations

import contextlib
from functools import lru_cache

import torch

PRECISIONS = ("auto", "fp32", "bf16")
BF16_CPU_FLAGS = ("amx_bf16", "avx512_bf16")


@lru_cache(maxsize=1)
def cpu_bf16_flags() -> tuple[str, ...]:
    """The CPU's bf16 matrix flags from /proc/cpuinfo (empty where unknown or absent)."""
    try:
        with open("/proc/cpuinfo") as f:
            for line in f:
                if line.startswith("flags"):
                    flags = set(line.split(":", 1)[1].split())
                    return tuple(flag for flag in BF16_CPU_FLAGS if flag in flags)
    except OSError:
        pass
    return ()


def cuda_bf16(device: str | torch.device) -> bool:
    """Whether ``device`` runs bf16 natively, as torch says: not counting emulation, which
    ``is_bf16_supported`` counts by default (a pre-Ampere GPU then "supports" it, slowly)."""
    index = torch.device(device).index
    if index is None or not torch.cuda.is_available():
        return torch.cuda.is_bf16_supported(including_emulation=False)
    with torch.cuda.device(index):
        return torch.cuda.is_bf16_supported(including_emulation=False)


def resolve(precision: str, device: str | torch.device) -> tuple[str, str]:
    """-> (fp32 | bf16, why) for a requested ``precision`` on ``device``."""
    if precision not in PRECISIONS:
        raise ValueError(f"train.precision must be one of {', '.join(PRECISIONS)}, got {precision!r}")
    if precision != "auto":
        return precision, "as configured"
    if torch.device(device).type == "cuda":
        if cuda_bf16(device):
            return "bf16", "auto: the CUDA device has bf16"
        return "fp32", "auto: the CUDA device has no native bf16 (compute capability below 8.0)"
    flags = cpu_bf16_flags()
    if flags:
        return "bf16", f"auto: the CPU has {', '.join(flags)}"
    return "fp32", "auto: the CPU has neither AMX-BF16 nor AVX512-BF16"


def autocast(precision: str, device: str | torch.device):
    """The autocast context for the trunks: bf16 under ``bf16``, a no-op under ``fp32``."""
    if precision == "bf16":
        return torch.autocast(torch.device(device).type, dtype=torch.bfloat16)
    return contextlib.nullcontext()
