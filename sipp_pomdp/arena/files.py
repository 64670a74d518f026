"""Where arena files are: the shipped task files, and a task name or path to a file.

A task is named by its file stem in the packaged ``arenas/`` folder (``goal``,
``goal_tunnel``, ...); only the top-level files are tasks, not ``examples/``.
Anything else is taken as a path to an Animal-AI file. This module sits at the
bottom of the arena (it reads only ``sipp_pomdp.data``), so the env, the CLI and
the Gymnasium registration all resolve names the same way.
"""

from __future__ import annotations

from pathlib import Path

from sipp_pomdp.data import data_dir

ARENA_SUFFIXES = (".yaml", ".yml")


def packaged_arenas() -> dict[str, Path]:
    """Arena files shipped with the package, by stem: the tasks."""
    return {p.stem: p for p in sorted(data_dir("arenas").glob("*.y*ml"))}


def resolve_arena(name_or_path) -> Path:
    """A path to an arena file from a task name or a path; a clear error otherwise."""
    path = Path(name_or_path)
    if path.is_file():
        return path
    shipped = packaged_arenas()
    if str(name_or_path) in shipped:
        return shipped[str(name_or_path)]
    raise FileNotFoundError(
        f"no arena file or task named {str(name_or_path)!r}; tasks: {', '.join(sorted(shipped))}; "
        "or give the path of an Animal-AI arena file"
    )


def arena_files(paths) -> list[Path]:
    """Files named, task names (as `arena show` takes them), and the .yaml/.yml files
    inside folders named, in order."""
    shipped = packaged_arenas()
    out = []
    for p in map(Path, paths):
        if p.is_dir():
            out.extend(sorted(q for q in p.rglob("*") if q.suffix in ARENA_SUFFIXES))
        elif not p.exists() and str(p) in shipped:
            out.append(shipped[str(p)])
        else:
            out.append(p)
    return out
