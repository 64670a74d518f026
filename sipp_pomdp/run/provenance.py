"""RUN/provenance.yaml: which code trained a run, at every start and resume.

A run can be trained across several commits (a sweep resumed after the code
moved on); a report must not mix runs of a REPLAY that was later corrected
with runs of the corrected one, so it prints the commits of every group.
Reading it needs only PyYAML (``report`` and ``--help`` stay free of torch).
"""

from __future__ import annotations

import importlib.metadata
import subprocess
import time
from pathlib import Path

import yaml

from sipp_pomdp.files import atomic_write

FILE = "provenance.yaml"


def code_version() -> dict:
    """The commit of the code that is running: ``{"commit": SHA, "dirty": bool}`` when this package
    is a tracked file of a git checkout (an editable install), else ``{"commit": None, "version":
    the package's version}`` (a wheel; one that lies inside some checkout's ignored .venv too)."""
    here = Path(__file__).resolve().parent

    def git(*args: str) -> str | None:
        try:
            done = subprocess.run(["git", "-C", str(here), *args], capture_output=True, text=True, timeout=10)
        except (OSError, subprocess.SubprocessError):
            return None
        return done.stdout.strip() if done.returncode == 0 else None

    if git("ls-files", "--error-unmatch", Path(__file__).name) is not None:
        commit = git("rev-parse", "HEAD")
        if commit:
            dirty = git("status", "--porcelain", "--untracked-files=no")
            return {"commit": commit, "dirty": bool(dirty)}
    try:
        version = importlib.metadata.version("sipp-pomdp")
    except importlib.metadata.PackageNotFoundError:
        version = "unknown"
    return {"commit": None, "version": version}


def record(run_dir: Path, live_steps: int, iteration: int) -> None:
    """RUN/provenance.yaml: one entry per start and resume, with the code's commit, so that a
    report can say which code trained each stretch of a run (rewritten atomically)."""
    path = Path(run_dir) / FILE
    starts = []
    if path.exists():
        starts = (yaml.safe_load(path.read_text()) or {}).get("starts", [])
    starts.append({"live_steps": int(live_steps), "iteration": int(iteration), **code_version(),
                   "time": time.strftime("%Y-%m-%dT%H:%M:%S%z")})
    header = "# Which code trained this run: an entry per start and resume (report reads it)\n"
    atomic_write(path, header + yaml.safe_dump({"starts": starts}, sort_keys=False))


def read_commits(run_dir: Path) -> list[str]:
    """The short commits (or versions) that trained a run, oldest first; [] before provenance.yaml."""
    path = Path(run_dir) / FILE
    if not path.is_file():
        return []
    out = []
    for start in (yaml.safe_load(path.read_text()) or {}).get("starts", []):
        name = start["commit"][:7] + ("+dirty" if start.get("dirty") else "") if start.get("commit") \
            else f"v{start.get('version', '?')}"
        if name not in out:
            out.append(name)
    return out
