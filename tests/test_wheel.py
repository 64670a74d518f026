"""The wheel (`pip wheel .`) ships the package's data: every arena file (examples too), agent
preset and sweep grid, under sipp_pomdp.<kind>_data, and setuptools builds it without warning."""

import shutil
import subprocess
import sys
import zipfile
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]
DATA = {"arenas": "sipp_pomdp/arenas_data", "agents": "sipp_pomdp/agents_data", "sweeps": "sipp_pomdp/sweeps_data"}


def _files(folder: Path) -> set[str]:
    return {p.relative_to(folder).as_posix() for p in folder.rglob("*")
            if p.is_file() and "__pycache__" not in p.parts and p.suffix != ".pyc"}


def test_the_wheel_holds_every_arena_preset_and_sweep_file(tmp_path):
    # built from a copy, so that the checkout gets no build/ or egg-info; without isolation and
    # dependencies (the dev extra's setuptools builds it): a few seconds
    src = tmp_path / "src"
    src.mkdir()
    for name in ("pyproject.toml", "README.md"):
        shutil.copy(REPO / name, src / name)
    for folder in ("sipp_pomdp", *DATA):
        shutil.copytree(REPO / folder, src / folder, ignore=shutil.ignore_patterns("__pycache__", "*.egg-info"))
    result = subprocess.run(
        [sys.executable, "-m", "pip", "wheel", "--no-deps", "--no-build-isolation", "--wheel-dir", str(tmp_path / "dist"),
         str(src)], capture_output=True, text=True, timeout=300)
    assert result.returncode == 0, result.stdout + result.stderr
    # e.g. a data folder that is importable but not listed in pyproject's packages
    assert "BuildBackendWarning" not in result.stderr, result.stderr
    (wheel,) = (tmp_path / "dist").glob("sipp_pomdp-*.whl")
    names = set(zipfile.ZipFile(wheel).namelist())
    for folder, package in DATA.items():
        expected = _files(REPO / folder)
        assert expected, folder
        shipped = {n[len(package) + 1:] for n in names if n.startswith(package + "/")}
        assert shipped == expected, (folder, sorted(expected ^ shipped))
    assert {"goal.yaml", "examples/12-everything.yaml"} <= _files(REPO / "arenas")  # the two levels
    modules = {"sipp_pomdp/" + p for p in _files(REPO / "sipp_pomdp") if p.endswith(".py")}
    assert modules <= names, sorted(modules - names)
