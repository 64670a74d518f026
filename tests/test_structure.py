"""The package's shape: which modules may import which, and where the task ids come from."""

from __future__ import annotations

import ast
from pathlib import Path

import sipp_pomdp

PACKAGE = Path(sipp_pomdp.__file__).parent


def _imported_modules(path: Path) -> set[str]:
    """Every module a file imports, at the top or inside functions; ``from a import b`` counts a.b too."""
    package = "sipp_pomdp." + ".".join(path.relative_to(PACKAGE).with_suffix("").parts)
    found = set()
    for node in ast.walk(ast.parse(path.read_text(), filename=str(path))):
        if isinstance(node, ast.Import):
            found.update(alias.name for alias in node.names)
        elif isinstance(node, ast.ImportFrom):
            if node.level:  # relative: from the file's package upwards
                base = package.rsplit(".", node.level)[0]
                module = f"{base}.{node.module}" if node.module else base
            else:
                module = node.module
            found.add(module)
            found.update(f"{module}.{alias.name}" for alias in node.names)
    return found


def _sipp_imports(path: Path) -> set[str]:
    return {m for m in _imported_modules(path) if m == "sipp_pomdp" or m.startswith("sipp_pomdp.")}


def _inside(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def test_arena_imports_nothing_above_it():
    """arena/ is the bottom half: it reads the shipped data folders and nothing else of the package
    (its command line lives in cli/arena.py)."""
    files = sorted((PACKAGE / "arena").glob("*.py"))
    assert len(files) > 5
    upward = {}
    for path in files:
        allowed = ["sipp_pomdp.arena", "sipp_pomdp.data"]
        bad = sorted(m for m in _sipp_imports(path)
                     if m != "sipp_pomdp" and not any(_inside(m, a) for a in allowed))
        if bad:
            upward[path.name] = bad
    assert not upward, upward


def test_agent_imports_neither_arena_nor_atari():
    """agent/ is the learning half: it knows Gymnasium spaces, not the arena, the Atari env, the env
    factories or the run layer that builds them; below it only the shared bottom modules."""
    files = sorted((PACKAGE / "agent").glob("*.py"))
    assert len(files) > 5
    allowed = ["sipp_pomdp.agent", "sipp_pomdp.files"]
    upward = {}
    for path in files:
        bad = sorted(m for m in _sipp_imports(path)
                     if m != "sipp_pomdp" and not any(_inside(m, a) for a in allowed))
        if bad:
            upward[path.name] = bad
    assert not upward, upward


def test_the_walker_sees_function_local_imports():
    """The check above would pass vacuously if the walker missed imports inside functions."""
    path = PACKAGE / "arena" / "config.py"
    assert "sipp_pomdp.arena.layout" in _imported_modules(path)  # load_arena_config's local import


def test_task_ids_are_the_task_files_and_todays_ids():
    from sipp_pomdp.arena.files import packaged_arenas
    from sipp_pomdp.registration import TASK_IDS

    assert TASK_IDS == {
        "goal": "SippPOMDP/Goal-v0",
        "goal_behind_wall": "SippPOMDP/GoalBehindWall-v0",
        "goal_tunnel": "SippPOMDP/GoalTunnel-v0",
        "goal_occluded_tunnel": "SippPOMDP/GoalOccludedTunnel-v0",
        "goal_on_wall": "SippPOMDP/GoalOnWall-v0",
    }
    assert list(TASK_IDS) == list(packaged_arenas())  # the top-level files only, not examples/


def test_every_subpackage_ships_in_the_wheel():
    """A new sipp_pomdp/<folder>/ that pyproject's packages list misses works in a checkout and breaks a wheel."""
    import tomllib

    listed = set(tomllib.loads((PACKAGE.parent / "pyproject.toml").read_text())["tool"]["setuptools"]["packages"])
    folders = {"sipp_pomdp." + ".".join(p.parent.relative_to(PACKAGE).parts)
               for p in PACKAGE.rglob("__init__.py") if p.parent != PACKAGE}
    assert folders <= listed, f"not in pyproject's packages: {sorted(folders - listed)}"
