"""Writing a benchmark's result rows: CSV (or JSON for a ``.json`` path), never half-written."""

from __future__ import annotations

import csv
import io
import json
from pathlib import Path

from sipp_pomdp.files import atomic_write


def write_rows(rows: list[dict], path) -> None:
    """The rows to ``path``: a JSON list if it ends in ``.json``, else CSV with the first row's keys as header."""
    path = Path(path)
    path.parent.mkdir(parents=True, exist_ok=True)
    if path.suffix == ".json":
        atomic_write(path, json.dumps(rows, indent=2) + "\n")
        return
    text = io.StringIO()
    writer = csv.DictWriter(text, fieldnames=list(rows[0]))
    writer.writeheader()
    writer.writerows(rows)
    atomic_write(path, text.getvalue())
