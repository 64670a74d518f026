"""The learning half knows only Gymnasium spaces: no module of sipp_pomdp/agent imports the arena,
the Atari env or the env factories (issue 16)."""

from __future__ import annotations

import ast
from pathlib import Path

import pytest

import sipp_pomdp.agent

FORBIDDEN = ("sipp_pomdp.arena", "sipp_pomdp.atari", "sipp_pomdp.envs")


def _imports(path: Path) -> set[str]:
    """Every module ``path`` imports, at the top or inside a function."""
    names = set()
    for node in ast.walk(ast.parse(path.read_text())):
        if isinstance(node, ast.Import):
            names |= {alias.name for alias in node.names}
        elif isinstance(node, ast.ImportFrom) and node.module and node.level == 0:
            names.add(node.module)
            names |= {f"{node.module}.{alias.name}" for alias in node.names}
    return names


def offenders() -> dict[str, list[str]]:
    agent = Path(sipp_pomdp.agent.__file__).parent
    found = {}
    for path in sorted(agent.rglob("*.py")):
        bad = sorted(n for n in _imports(path) if any(n == f or n.startswith(f + ".") for f in FORBIDDEN))
        if bad:
            found[str(path.relative_to(agent))] = bad
    return found


@pytest.mark.xfail(strict=True, reason="agent/environments.py moves to run/ (issue 16)")
def test_agent_imports_neither_arena_nor_atari():
    assert offenders() == {}


def test_environments_py_is_the_only_offender_left():
    """Until the move: nothing else in agent/ imports the envs (drop this test with the xfail above)."""
    assert set(offenders()) <= {"environments.py"}
