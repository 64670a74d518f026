"""The live display: a progress table of the runs (state, live steps, steps/s, newest success
rate or score, ETA), redrawn in place on a terminal or logged line by line to a pipe."""

from __future__ import annotations

import sys
import time

from sipp_pomdp.run.sweep.grid import Cell
from sipp_pomdp.run.sweep.planning import read_progress


def duration(seconds: float | None) -> str:
    if seconds is None or seconds != seconds or seconds == float("inf"):
        return "-"
    seconds = int(seconds)
    if seconds >= 3600:
        return f"{seconds // 3600}h{seconds % 3600 // 60:02d}m"
    return f"{seconds // 60}m{seconds % 60:02d}s"


def progress_table(cells: list[Cell], states: dict[str, str]) -> list[str]:
    """One line per run: state, live steps, steps/s, newest success rate or score, ETA."""
    metric_name = "success" if cells and cells[0].env_kind == "arena" else "score"
    width = max([len(c.name) for c in cells] + [3])
    state_width = max([len(s) for s in states.values()] + [9])
    lines = [f"{'run':<{width}}  {'state':<{state_width}} {'live steps':>21} {'steps/s':>8} {metric_name:>8} {'ETA':>7}"]
    for cell in cells:
        p = read_progress(cell.run_dir, cell.metric)
        total = cell.config["total_steps"]
        steps = f"{p['live_steps'] or 0:,}/{total:,}"
        sps = "-" if p["sps"] is None else f"{p['sps']:.0f}"
        value = "-" if p["metric"] is None else (f"{p['metric']:.2f}" if cell.metric == "success_rate"
                                                 else f"{p['metric']:.0f}")
        eta = (duration((total - (p["live_steps"] or 0)) / p["sps"])
               if states[cell.name] == "running" and p["sps"] else "-")
        lines.append(f"{cell.name:<{width}}  {states[cell.name]:<{state_width}} {steps:>21} {sps:>8} {value:>8} {eta:>7}")
    kinds = [s.split(" (")[0] for s in states.values()]  # one count for the runs elsewhere, whatever their PIDs
    counts = {s: kinds.count(s) for s in dict.fromkeys(kinds)}
    lines.append("  ".join(f"{s}: {n}" for s, n in counts.items()))
    return lines


class Display:
    """The live table: redrawn in place on a terminal; on a pipe or file, a line per event and the
    running rows every ``plain_every`` seconds."""

    def __init__(self, cells: list[Cell], states: dict[str, str], refresh: float, stream=None):
        self.cells, self.states, self.refresh = cells, states, refresh
        self.stream = stream or sys.stdout
        self.tty = self.stream.isatty()
        self.plain_every = max(refresh, 30.0)
        self.drawn, self.last = 0, 0.0

    def event(self, text: str) -> None:
        if self.tty:
            self._clear()
        print(f"[{time.strftime('%H:%M:%S')}] {text}", file=self.stream, flush=True)
        if self.tty:
            self.draw(force=True)

    def final(self) -> None:
        """The whole table, once, at the end."""
        if self.tty:
            self._clear()
        print("\n".join(progress_table(self.cells, self.states)), file=self.stream, flush=True)

    def _clear(self) -> None:
        if self.drawn:
            self.stream.write(f"\x1b[{self.drawn}F\x1b[J")
            self.drawn = 0

    def draw(self, force: bool = False) -> None:
        now = time.monotonic()
        if not force and now - self.last < (self.refresh if self.tty else self.plain_every):
            return
        self.last = now
        lines = progress_table(self.cells, self.states)
        if self.tty:
            self._clear()
            self.stream.write("\n".join(lines) + "\n")
            self.drawn = len(lines)
        else:
            running = [ln for cell, ln in zip(self.cells, lines[1:-1]) if self.states[cell.name] == "running"]
            for ln in [lines[0]] + running + [lines[-1]] if running else [lines[-1]]:
                print(f"[{time.strftime('%H:%M:%S')}] {ln}", file=self.stream)
        self.stream.flush()
