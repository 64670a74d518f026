"""A stop that loses at most one iteration: SIGTERM (a sweep, a scheduler, `kill`) or a first
Ctrl-C asks the training loop to finish its iteration and write a checkpoint before it exits.

Without it a stop lost everything since the last periodic checkpoint (up to
``train.checkpoint_every`` live steps a run). A second Ctrl-C stops at once, as before; a
SIGKILL still loses what came after the last checkpoint.
"""

from __future__ import annotations

import signal
import sys
import threading


class Stopped(Exception):
    """The loop stopped on a signal after writing its checkpoint; ``returncode`` is the shell's
    128 + the signal's number (143 for SIGTERM, 130 for Ctrl-C)."""

    def __init__(self, signum: int, message: str):
        super().__init__(message)
        self.returncode = 128 + signum


class StopRequest:
    """While entered, SIGTERM and SIGINT set ``signum`` instead of stopping the process; a SIGINT
    after any request raises KeyboardInterrupt. Outside the main thread (where Python cannot set
    signal handlers, as in a Ray worker) it installs nothing and never requests a stop."""

    def __init__(self, name: str = "train"):
        self.name = name
        self.signum: int | None = None
        self._previous: dict[int, object] = {}

    @property
    def requested(self) -> bool:
        return self.signum is not None

    def __enter__(self) -> StopRequest:
        if threading.current_thread() is threading.main_thread():
            for signum in (signal.SIGTERM, signal.SIGINT):
                self._previous[signum] = signal.signal(signum, self._handle)
        return self

    def __exit__(self, *exc) -> None:
        for signum, handler in self._previous.items():
            signal.signal(signum, handler)
        self._previous.clear()

    def _handle(self, signum: int, _frame) -> None:
        if self.requested:
            if signum == signal.SIGINT:
                raise KeyboardInterrupt  # asked twice: stop now, from the last checkpoint
            return  # a sweep's SIGTERM after the terminal's Ctrl-C: already stopping
        self.signum = signum
        print(f"sipp-pomdp {self.name}: {signal.Signals(signum).name}: stopping at the end of this iteration "
              f"with a checkpoint{' (Ctrl-C again to stop at once)' if signum == signal.SIGINT else ''}",
              file=sys.stderr, flush=True)
