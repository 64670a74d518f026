"""The report at the end of a sweep: `report` on the sweep folder, one per set variant."""

from __future__ import annotations

import sys
from pathlib import Path

from sipp_pomdp.run.report import ReportError, make_atari_report, make_report
from sipp_pomdp.run.sweep.grid import Cell


def write_reports(cells: list[Cell], out: Path) -> list[Path]:
    """`report` on the sweep folder: one per set variant (OUT/report, or OUT/report/VARIANT)."""
    make = make_atari_report if cells[0].env_kind == "atari" else make_report
    variants = list(dict.fromkeys(c.variant for c in cells))
    written = []
    for variant in variants:
        run_dirs = [c.run_dir for c in cells if c.variant == variant and (c.run_dir / "metrics.csv").is_file()]
        target = out / "report" / variant if variant else out / "report"
        if not run_dirs:
            continue
        try:
            written += make(run_dirs, target)
        except ReportError as exc:
            print(f"sipp-pomdp sweep: no report in {target}: {exc}", file=sys.stderr)
    return written
