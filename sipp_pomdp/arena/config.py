"""Animal-AI arena files: a safe YAML loader and validated frozen dataclasses.

The loader knows exactly the Animal-AI tags (``!ArenaConfig``, ``!Arena``,
``!Item``, ``!Vector3``, ``!RGB``) on top of ``yaml.SafeLoader``, so no tag can
construct an arbitrary Python object. Every node keeps its line, and every
validation error names the file, the line, the arena, the item and the field,
and says what was expected.
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import yaml

from sipp_pomdp.arena.catalogue import CATALOGUE, canonical_name, supported_names

RANDOM = -1.0  # Animal-AI's "draw this component at random"


class ArenaFileError(ValueError):
    """A problem in an arena file; the message says where and what was expected."""


@dataclass(frozen=True)
class Vector3:
    x: float
    y: float
    z: float

    def as_tuple(self) -> tuple[float, float, float]:
        return (self.x, self.y, self.z)


@dataclass(frozen=True)
class RGB:
    r: float
    g: float
    b: float


@dataclass(frozen=True)
class Item:
    """One ``!Item`` entry: a type and per-copy lists (missing = random)."""

    name: str  # canonical catalogue name
    positions: tuple[Vector3, ...] = ()
    rotations: tuple[float, ...] = ()
    sizes: tuple[Vector3, ...] = ()
    colors: tuple[RGB, ...] = ()
    line: int = 0
    source_name: str = ""  # the name as written (an old alias, say)

    @property
    def copies(self) -> int:
        """Animal-AI spawns as many copies as its longest list (at least one)."""
        return max(len(self.positions), len(self.rotations), len(self.sizes), 1)


@dataclass(frozen=True)
class Arena:
    index: int
    time_limit: int = 0  # agent steps; 0 = none
    pass_mark: float | None = None  # None when the file sets none
    blackouts: tuple[int, ...] = ()
    items: tuple[Item, ...] = ()
    line: int = 0


@dataclass(frozen=True)
class ArenaConfig:
    path: str
    arenas: tuple[Arena, ...]
    randomize_arenas: bool = False
    options: dict[str, Any] = field(default_factory=dict)  # other global keys, kept as read


# --------------------------------------------------------------------------- YAML


class _Node(dict):
    """A mapping that remembers the tag and the line of itself and of each key."""

    tag: str = ""
    line: int = 0
    key_lines: dict[str, int]


class _Seq(list):
    line: int = 0


class _ArenaLoader(yaml.SafeLoader):
    """SafeLoader plus the five Animal-AI tags; every mapping keeps line numbers."""


def _construct_tagged(tag: str):
    def construct(loader: yaml.SafeLoader, node: yaml.Node) -> _Node:
        if not isinstance(node, yaml.MappingNode):
            raise yaml.constructor.ConstructorError(
                None, None, f"{tag} must be a mapping ({{key: value, ...}})", node.start_mark
            )
        out = _Node()
        out.tag = tag
        out.line = node.start_mark.line + 1
        out.key_lines = {}
        for key_node, value_node in node.value:
            key = loader.construct_object(key_node, deep=True)
            out[key] = loader.construct_object(value_node, deep=True)
            out.key_lines[key] = key_node.start_mark.line + 1
        return out

    return construct


def _construct_plain_mapping(loader: yaml.SafeLoader, node: yaml.MappingNode) -> _Node:
    return _construct_tagged("")(loader, node)


def _construct_plain_sequence(loader: yaml.SafeLoader, node: yaml.SequenceNode) -> _Seq:
    out = _Seq(loader.construct_object(child, deep=True) for child in node.value)
    out.line = node.start_mark.line + 1
    return out


for _tag in ("!ArenaConfig", "!Arena", "!Item", "!Vector3", "!RGB"):
    _ArenaLoader.add_constructor(_tag, _construct_tagged(_tag))
_ArenaLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_MAPPING_TAG, _construct_plain_mapping)
_ArenaLoader.add_constructor(yaml.resolver.BaseResolver.DEFAULT_SEQUENCE_TAG, _construct_plain_sequence)


# --------------------------------------------------------------------------- validation


class _Where:
    """Builds 'file:line: arena 0, item 2 (Wall), field 'sizes'' prefixes."""

    def __init__(self, path: str):
        self.path = path

    def error(self, line: int, what: str, *, arena=None, item=None, field_name=None) -> ArenaFileError:
        parts = []
        if arena is not None:
            parts.append(f"arena {arena}")
        if item is not None:
            parts.append(f"item {item}")
        if field_name is not None:
            parts.append(f"field '{field_name}'")
        where = ", ".join(parts)
        return ArenaFileError(f"{self.path}:{line}: {where + ': ' if where else ''}{what}")


def _line_of(node: Any, key: str | None, default: int) -> int:
    if isinstance(node, _Node):
        if key is not None and key in node.key_lines:
            return node.key_lines[key]
        return node.line or default
    return getattr(node, "line", default) or default


def _number(value: Any, where: _Where, line: int, **ctx) -> float:
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise where.error(line, f"expected a number, got {value!r}", **ctx)
    if not math.isfinite(value):
        raise where.error(line, f"expected a finite number, got {value!r}", **ctx)
    return float(value)


def _components(value: Any, tag: str, keys: str, where: _Where, line: int, **ctx) -> tuple[list[float], int]:
    """The numbers of a ``!Vector3`` / ``!RGB`` mapping (missing keys are 0) and its line."""
    braces = ", ".join(f"{k}: .." for k in keys)
    if not isinstance(value, _Node) or value.tag not in (tag, ""):
        raise where.error(line, f"expected {tag} {{{braces}}}, got {value!r}", **ctx)
    line = value.line or line
    unknown = set(value) - set(keys)
    if unknown:
        raise where.error(line, f"{tag} has unknown keys {sorted(unknown)}; expected {', '.join(keys)}", **ctx)
    return [_number(value.get(k, 0), where, _line_of(value, k, line), **ctx) for k in keys], line


def _vector(value: Any, where: _Where, line: int, **ctx) -> Vector3:
    comps, _ = _components(value, "!Vector3", "xyz", where, line, **ctx)
    return Vector3(*comps)


def _rgb(value: Any, where: _Where, line: int, **ctx) -> RGB:
    comps, line = _components(value, "!RGB", "rgb", where, line, **ctx)
    for c in comps:
        if c != RANDOM and not 0 <= c <= 255:
            raise where.error(line, f"expected colour components in 0..255 (or -1 for random), got {c}", **ctx)
    return RGB(*comps)


def _list(value: Any, where: _Where, line: int, **ctx) -> list:
    if value is None:
        return []
    if not isinstance(value, list):
        raise where.error(line, f"expected a list, got {value!r}", **ctx)
    return value


# Fields an !Item may carry that this engine reads; others (symbolNames, spawner
# settings, ...) belong to object types outside the catalogue and are ignored.
_ITEM_FIELDS = {"name", "positions", "rotations", "sizes", "colors"}


def _item(node: Any, where: _Where, arena: int, index: int, lenient: bool) -> Item | None:
    line = _line_of(node, None, 0)
    if not isinstance(node, _Node) or node.tag not in ("!Item", ""):
        raise where.error(line, f"expected an !Item mapping, got {node!r}", arena=arena, item=index)
    if "name" not in node:
        raise where.error(line, "missing 'name' (the object type)", arena=arena, item=index)
    raw_name = node["name"]
    if not isinstance(raw_name, str):
        raise where.error(_line_of(node, "name", line), f"expected an object type name, got {raw_name!r}",
                          arena=arena, item=index, field_name="name")
    name = canonical_name(raw_name)
    label = f"{index} ({raw_name})"
    if name is None:
        message = (f"unknown object type {raw_name!r}; supported types: {', '.join(supported_names())}")
        if lenient:
            warnings.warn(f"{where.path}:{_line_of(node, 'name', line)}: arena {arena}, item {index}: "
                          f"skipping unknown object type {raw_name!r} (--lenient)", stacklevel=2)
            return None
        raise where.error(_line_of(node, "name", line), message, arena=arena, item=label, field_name="name")

    def ctx(f):
        return dict(arena=arena, item=label, field_name=f)

    positions = tuple(_vector(v, where, _line_of(node, "positions", line), **ctx("positions"))
                      for v in _list(node.get("positions"), where, _line_of(node, "positions", line), **ctx("positions")))
    rotations = tuple(_number(v, where, _line_of(node, "rotations", line), **ctx("rotations"))
                      for v in _list(node.get("rotations"), where, _line_of(node, "rotations", line), **ctx("rotations")))
    sizes = tuple(_vector(v, where, _line_of(node, "sizes", line), **ctx("sizes"))
                  for v in _list(node.get("sizes"), where, _line_of(node, "sizes", line), **ctx("sizes")))
    colors = tuple(_rgb(v, where, _line_of(node, "colors", line), **ctx("colors"))
                   for v in _list(node.get("colors"), where, _line_of(node, "colors", line), **ctx("colors")))
    return Item(name=name, positions=positions, rotations=rotations, sizes=sizes, colors=colors,
                line=line, source_name=raw_name)


def _first(node: _Node, *keys: str):
    for k in keys:
        if k in node:
            return k, node[k]
    return None, None


def _arena(node: Any, index: int, where: _Where, lenient: bool) -> Arena:
    line = _line_of(node, None, 0)
    if not isinstance(node, _Node) or node.tag not in ("!Arena", ""):
        raise where.error(line, f"expected an !Arena mapping, got {node!r}", arena=index)
    key, t = _first(node, "timeLimit", "t")
    time_limit = 0
    if key is not None:
        tl = _number(t, where, _line_of(node, key, line), arena=index, field_name=key)
        if tl < 0 or tl != int(tl):
            raise where.error(_line_of(node, key, line), f"expected a whole number of steps >= 0, got {t!r}",
                              arena=index, field_name=key)
        time_limit = int(tl)
    key, pm = _first(node, "passMark", "pass_mark")
    pass_mark = None if key is None else _number(pm, where, _line_of(node, key, line), arena=index, field_name=key)
    blackouts_raw = _list(node.get("blackouts"), where, _line_of(node, "blackouts", line), arena=index,
                          field_name="blackouts")
    blackouts = []
    for b in blackouts_raw:
        v = _number(b, where, _line_of(node, "blackouts", line), arena=index, field_name="blackouts")
        if v != int(v):
            raise where.error(_line_of(node, "blackouts", line), f"expected whole frame numbers, got {b!r}",
                              arena=index, field_name="blackouts")
        blackouts.append(int(v))
    if any(b < 0 for b in blackouts) and len(blackouts) != 1:
        raise where.error(_line_of(node, "blackouts", line),
                          "a negative blackout [-N] (toggle every N frames) must be the only entry",
                          arena=index, field_name="blackouts")
    items_raw = _list(node.get("items"), where, _line_of(node, "items", line), arena=index, field_name="items")
    items = tuple(i for i in (_item(n, where, index, j, lenient) for j, n in enumerate(items_raw)) if i is not None)
    return Arena(index=index, time_limit=time_limit, pass_mark=pass_mark, blackouts=tuple(blackouts),
                 items=items, line=line)


def parse_arena_config(text: str, path: str = "<string>", *, lenient: bool = False) -> ArenaConfig:
    """Parse and validate the text of an Animal-AI arena file."""
    where = _Where(path)
    try:
        root = yaml.load(text, Loader=_ArenaLoader)  # noqa: S506 - _ArenaLoader is a SafeLoader
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else 0
        problem = exc.problem or str(exc)
        if "could not determine a constructor for the tag" in problem:
            problem += " (known tags: !ArenaConfig, !Arena, !Item, !Vector3, !RGB)"
        raise where.error(line, f"invalid YAML: {problem}") from None
    except yaml.YAMLError as exc:
        raise where.error(0, f"invalid YAML: {exc}") from None
    if not isinstance(root, _Node) or root.tag not in ("!ArenaConfig", ""):
        raise where.error(getattr(root, "line", 1), "expected the file to be an !ArenaConfig mapping with 'arenas'")
    if "arenas" not in root:
        raise where.error(root.line, "missing 'arenas' (a mapping 0: !Arena, 1: !Arena, ...)")
    arenas_node = root["arenas"]
    if not isinstance(arenas_node, _Node):
        raise where.error(_line_of(root, "arenas", root.line), "expected 'arenas' to map numbers to !Arena")
    arenas = []
    for key, node in arenas_node.items():
        if isinstance(key, bool) or not isinstance(key, int) or key < 0:
            raise where.error(_line_of(arenas_node, key, 0), f"expected an arena number 0, 1, ..., got {key!r}")
        arenas.append(_arena(node, key, where, lenient))
    if not arenas:
        raise where.error(_line_of(root, "arenas", root.line), "the file defines no arenas")
    arenas.sort(key=lambda a: a.index)
    options = {k: v for k, v in root.items() if k not in ("arenas",)}
    randomize = options.pop("randomizeArenas", False)
    if not isinstance(randomize, bool):
        raise where.error(_line_of(root, "randomizeArenas", root.line), f"expected true or false, got {randomize!r}",
                          field_name="randomizeArenas")
    return ArenaConfig(path=path, arenas=tuple(arenas), randomize_arenas=randomize, options=options)


def load_arena_config(path: str | Path, *, lenient: bool = False) -> ArenaConfig:
    """Read and validate an arena file; raises ArenaFileError with file and line."""
    path = Path(path)
    try:
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ArenaFileError(f"{path}: no such arena file") from None
    except UnicodeDecodeError as exc:
        raise ArenaFileError(f"{path}: not a UTF-8 text file ({exc})") from None
    return parse_arena_config(text, str(path), lenient=lenient)


__all__ = ["ArenaFileError", "Vector3", "RGB", "Item", "Arena", "ArenaConfig", "RANDOM",
           "parse_arena_config", "load_arena_config", "CATALOGUE"]
