"""The package's shape: which modules may import which, and where the task ids come from."""

from __future__ import annotations

import ast
from pathlib import Path

import sipp_pomdp

PACKAGE = Path(sipp_pomdp.__file__).parent


def _imported_modules(path: Path, module_level_only: bool = False) -> set[str]:
    """Every module a file imports, inside functions and ``if TYPE_CHECKING:`` too unless
    ``module_level_only``; ``from a import b`` counts a.b too."""
    package = "sipp_pomdp." + ".".join(path.relative_to(PACKAGE).with_suffix("").parts)
    return _imports_in(path.read_text(), package, module_level_only, filename=str(path))


def _imports_in(source: str, package: str, module_level_only: bool = False, filename: str = "<source>") -> set[str]:
    tree = ast.parse(source, filename=filename)
    found = set()
    for node in tree.body if module_level_only else ast.walk(tree):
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


def _sipp_imports(path: Path, module_level_only: bool = False) -> set[str]:
    return {m for m in _imported_modules(path, module_level_only) if _inside(m, "sipp_pomdp")}


def _inside(module: str, package: str) -> bool:
    return module == package or module.startswith(package + ".")


def _modules() -> dict[str, Path]:
    """Every module of the package by dotted name (a package by its own name, not ``__init__``)."""
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imports_beyond(folder: str, allowed: list[str]) -> dict[str, list[str]]:
    """file name -> the package modules it imports outside ``allowed``, for every file of ``folder``."""
    files = sorted((PACKAGE / folder).glob("*.py"))
    assert len(files) > 5
    found = {}
    for path in files:
        bad = sorted(m for m in _sipp_imports(path) if m != "sipp_pomdp" and not any(_inside(m, a) for a in allowed))
        if bad:
            found[path.name] = bad
    return found


def test_arena_imports_nothing_above_it():
    """arena/ is the bottom half: it reads the shipped data folders and nothing else of the package
    (its command line lives in cli/arena.py)."""
    upward = _imports_beyond("arena", ["sipp_pomdp.arena", "sipp_pomdp.data"])
    assert not upward, upward


def test_agent_imports_neither_arena_nor_atari():
    """agent/ is the learning half: it knows Gymnasium spaces, not the arena, the Atari env, the env
    factories or the run layer that builds them; below it only the shared bottom modules."""
    upward = _imports_beyond("agent", ["sipp_pomdp.agent", "sipp_pomdp.files", "sipp_pomdp.cores"])
    assert not upward, upward


def test_agent_imports_nothing_of_the_env_slots():
    """The learner is handed its env slots (sipp_pomdp.agent.slots names what it needs of them): no
    module of agent/ imports sipp_pomdp.vector, the package that starts env processes and steps envs,
    not even inside a function."""
    found = {path.name: sorted(m for m in _sipp_imports(path) if _inside(m, "sipp_pomdp.vector"))
             for path in sorted((PACKAGE / "agent").glob("*.py"))}
    assert {name: bad for name, bad in found.items() if bad} == {}


def test_env_slots_know_no_learner():
    """vector/ sits beside the envs, below the run layer: it imports neither agent/ nor run/."""
    files = sorted((PACKAGE / "vector").glob("*.py"))
    assert {p.name for p in files} >= {"__init__.py", "slots.py", "shared.py"}
    for path in files:
        bad = sorted(m for m in _sipp_imports(path) if _inside(m, "sipp_pomdp.agent") or _inside(m, "sipp_pomdp.run"))
        assert not bad, f"{path.name} imports {bad}"


# who may import the run layer: the command line, the run layer itself and the benchmarks (bench train
# and atari build their envs with run.envs, as training does)
MAY_IMPORT_RUN = ("sipp_pomdp.cli", "sipp_pomdp.run", "sipp_pomdp.bench")


def test_run_layer_is_the_only_meeting_place():
    for name, path in _modules().items():
        if name.startswith(MAY_IMPORT_RUN):
            continue
        bad = sorted(m for m in _sipp_imports(path) if _inside(m, "sipp_pomdp.run"))
        assert not bad, f"{name} imports the run layer: {bad}"


def _cycle(graph: dict[str, set[str]]) -> list[str] | None:
    """One import cycle of ``graph`` (module -> the modules it imports), or None."""
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(name: str, path: list[str]) -> list[str] | None:
        state[name] = 1
        for dep in sorted(graph.get(name, ())):
            if state.get(dep) == 1:
                return path[path.index(dep):] + [dep]
            if dep not in state and (found := visit(dep, path + [dep])):
                return found
        state[name] = 2
        return None

    for name in sorted(graph):
        if name not in state and (found := visit(name, [name])):
            return found
    return None


def _graph(modules: dict[str, Path], module_level_only: bool) -> dict[str, set[str]]:
    return {name: {m for m in _sipp_imports(path, module_level_only) if m in modules and m != name}
            for name, path in modules.items()}


def test_no_import_cycle_among_module_level_imports():
    found = _cycle(_graph(_modules(), module_level_only=True))
    assert found is None, "import cycle: " + " -> ".join(found)


def test_arena_modules_import_in_one_direction():
    """objects -> builders -> catalogue -> geometry -> config -> layout -> world -> env: no circle
    among arena/'s modules even counting imports inside functions and under ``if TYPE_CHECKING:``
    (a type-only or deferred dependency is still a dependency)."""
    arena = {name: path for name, path in _modules().items() if _inside(name, "sipp_pomdp.arena")}
    found = _cycle(_graph(arena, module_level_only=False))
    assert found is None, "arena import circle: " + " -> ".join(found)


def test_the_cycle_check_finds_a_circle():
    assert _cycle({"a": {"b"}, "b": {"c"}, "c": {"a"}}) == ["a", "b", "c", "a"]
    assert _cycle({"a": {"b"}, "b": set(), "c": {"a", "b"}}) is None


def test_the_walker_sees_function_local_and_type_checking_imports():
    """The checks above would pass vacuously if the walker missed imports inside functions or
    under ``if TYPE_CHECKING:``."""
    path = PACKAGE / "cli" / "bench.py"
    assert "sipp_pomdp.bench.train" in _imported_modules(path)  # a local import: torch waits for --help
    assert "sipp_pomdp.bench.train" not in _imported_modules(path, module_level_only=True)
    probe = "from typing import TYPE_CHECKING\nif TYPE_CHECKING:\n    from .layout import Placed\n"
    assert "sipp_pomdp.arena.layout" in _imports_in(probe, "sipp_pomdp.arena.builders")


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


def _duplicate_code(folder: Path) -> str:
    """pylint's duplicate-code report (R0801) on ``folder`` at six lines, imports, docstrings,
    comments and signatures ignored: the project's bar for a repeated block."""
    import subprocess
    import sys

    args = [sys.executable, "-m", "pylint", "--disable=all", "--enable=duplicate-code", "--min-similarity-lines=6",
            "--ignore-imports=yes", "--ignore-docstrings=yes", "--ignore-comments=yes", "--ignore-signatures=yes",
            "--score=no", str(folder)]
    done = subprocess.run(args, capture_output=True, text=True, timeout=300)
    assert done.returncode in (0, 8), done.stderr[-2000:]  # 8: refactor messages only
    return done.stdout


def test_no_block_of_six_lines_repeats_in_the_package():
    report = _duplicate_code(PACKAGE)
    assert "R0801" not in report, report[-4000:]


def test_the_duplicate_check_finds_a_repeated_block(tmp_path):
    body = "".join(f"    total = total * {n} + x{n}\n" for n in range(6))
    for name in ("a", "b"):
        (tmp_path / f"{name}.py").write_text(f"def {name}(total, x0, x1, x2, x3, x4, x5):\n{body}    return total\n")
    assert "R0801" in _duplicate_code(tmp_path)
