"""The package's import structure, read from the source with ``ast`` (nothing is imported)."""

from __future__ import annotations

import ast
from pathlib import Path

PACKAGE = Path(__file__).resolve().parents[1] / "sipp_pomdp"
# who may import the run layer: the command line, the run layer itself and the benchmarks (bench train
# and atari build their envs with run.envs, as training does)
MAY_IMPORT_RUN = ("sipp_pomdp.cli", "sipp_pomdp.run", "sipp_pomdp.bench")


def _modules() -> dict[str, Path]:
    out = {}
    for path in sorted(PACKAGE.rglob("*.py")):
        parts = list(path.relative_to(PACKAGE.parent).with_suffix("").parts)
        if parts[-1] == "__init__":
            parts = parts[:-1]
        out[".".join(parts)] = path
    return out


def _imports(path: Path, module_level_only: bool) -> set[str]:
    """The sipp_pomdp modules ``path`` imports (``from a import b`` counts as a.b when a.b is a module)."""
    tree = ast.parse(path.read_text())
    nodes = tree.body if module_level_only else list(ast.walk(tree))
    names = set()
    for node in nodes:
        if isinstance(node, ast.Import):
            names.update(a.name for a in node.names)
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names.update(f"{node.module}.{a.name}" for a in node.names)
    return {n for n in names if n == "sipp_pomdp" or n.startswith("sipp_pomdp.")}


def test_run_layer_is_the_only_meeting_place():
    modules = _modules()
    for name, path in modules.items():
        if name.startswith(MAY_IMPORT_RUN):
            continue
        bad = sorted(n for n in _imports(path, module_level_only=False)
                     if n == "sipp_pomdp.run" or n.startswith("sipp_pomdp.run."))
        assert not bad, f"{name} imports the run layer: {bad}"


def test_no_import_cycle_among_module_level_imports():
    modules = _modules()
    graph = {name: {n for n in _imports(path, module_level_only=True) if n in modules and n != name}
             for name, path in modules.items()}
    state: dict[str, int] = {}  # 1: on the current path, 2: done

    def visit(name: str, path: list[str]) -> None:
        state[name] = 1
        for dep in sorted(graph[name]):
            if state.get(dep) == 1:
                cycle = path[path.index(dep):] + [dep] if dep in path else [name, dep]
                raise AssertionError("import cycle: " + " -> ".join(cycle))
            if dep not in state:
                visit(dep, path + [dep])
        state[name] = 2

    for name in sorted(graph):
        if name not in state:
            visit(name, [name])
