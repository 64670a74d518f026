"""How many cores this process may use: read once from its affinity mask, for the env slots'
workers (sipp_pomdp.vector) and the learner's torch threads (sipp_pomdp.agent) alike.

It sits at the bottom of the package (it imports nothing of it) and starts nothing.
"""

from __future__ import annotations

import os


def usable_cores() -> int:
    """The cores this process may run on (its affinity mask; every core where that is unknown)."""
    try:
        return len(os.sched_getaffinity(0))
    except (AttributeError, OSError):  # not Linux
        return os.cpu_count() or 1


def auto_threads() -> int:
    """Torch threads for the update: the cores this process may run on.

    That is every core unless the process was pinned (``taskset -c 0 ...``,
    a cluster's cpuset), which is how to run two trainings side by side: a
    thread more than there are free cores makes every op wait for a
    descheduled thread (measured here: 2 threads on 2 busy cores ran the
    update 6x slower than 1). An earlier rule subtracted the load average at
    start, which ran a lone training single-threaded when another job had
    just finished. OMP_NUM_THREADS, where set lower, caps it: a scheduler that
    grants CPUs without pinning them (Ray; `sipp-pomdp sweep --backend ray`
    sets it to the CPUs a run asked for) says so that way.
    """
    cores = usable_cores()
    asked = os.environ.get("OMP_NUM_THREADS", "").strip()
    if asked.isdigit() and int(asked) > 0:
        cores = min(cores, int(asked))
    return max(1, cores)
