"""glibc's heap kept between minibatches: a learner's process frees and reallocates the same
tens of megabytes of activations and gradients every minibatch, and glibc gives freed memory at
the heap's top back to the OS once more than its trim threshold (2x its mmap threshold, which
grows to at most 32 MB) is free, so the next minibatch page-faults it in again. A lever of
``sipp-pomdp bench learner --malloc keep`` against ``default``, not yet PPO's: on the shared
2-vCPU EPYC it was within the noise (docs/learner_speed.md).
"""

from __future__ import annotations

import ctypes
import ctypes.util
from functools import lru_cache

M_TRIM_THRESHOLD = -1  # glibc's mallopt parameters (malloc.h)
M_MMAP_THRESHOLD = -3
MMAP_THRESHOLD = 32 << 20  # glibc's largest: allocations above it (a rollout, a buffer) are still mapped
TRIM_THRESHOLD = 1 << 30   # keep up to 1 GB of freed heap for the next minibatch


@lru_cache(maxsize=1)
def keep_freed_memory() -> bool:
    """Raise glibc's trim threshold (and fix its mmap threshold at 32 MB) for this process ->
    whether it applied (False off glibc). The process's resident size then stays at its peak."""
    name = ctypes.util.find_library("c")
    try:
        libc = ctypes.CDLL(name) if name else None
        mallopt = libc.mallopt if libc is not None else None
    except (OSError, AttributeError):
        return False
    if mallopt is None:
        return False
    return bool(mallopt(M_MMAP_THRESHOLD, MMAP_THRESHOLD)) and bool(mallopt(M_TRIM_THRESHOLD, TRIM_THRESHOLD))
