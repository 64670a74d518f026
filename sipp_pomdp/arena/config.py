"""Animal-AI arena files: a safe YAML loader and validated frozen dataclasses.

The loader knows exactly the Animal-AI tags (``!ArenaConfig``, ``!Arena``,
``!Item``, ``!Vector3``, ``!RGB``) on top of ``yaml.SafeLoader``, so no tag can
construct an arbitrary Python object. Every node keeps its line, and every
validation error names the file, the line, the arena, the item and the field,
and says what was expected.

Hostile or careless files fail the same way: messages show a user's value
only up to ``MAX_SHOWN`` characters (an alias bomb must not be printed),
nesting too deep and numbers too large are errors, and files over
``MAX_FILE_BYTES`` are refused before they are parsed. libyaml's C parser is
used where installed (same tags, same line numbers, ~10x faster).
"""

from __future__ import annotations

import math
import re
import warnings
from dataclasses import dataclass, field
from pathlib import Path
from typing import Any

import numpy as np
import yaml

from sipp_pomdp.arena.catalogue import CATALOGUE, canonical_name, supported_names
from sipp_pomdp.arena.geometry import (ARENA_SIZE, GEOMS_PER_OBJECT, MAX_GEOMS, OVERLAP_MEMORY_LIMIT, overlap_memory,
                                      overlapping_geom_pairs)
from sipp_pomdp.arena.objects import Placed

RANDOM = -1.0  # Animal-AI's "draw this component at random"
MAX_FILE_BYTES = 2_000_000  # ~20,000 items; Animal-AI's competition files are a few kB
MAX_SHOWN = 60  # characters of a user's value shown in a message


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


class _ArenaLoader(getattr(yaml, "CSafeLoader", yaml.SafeLoader)):
    """SafeLoader (libyaml's where installed) plus the five Animal-AI tags; every
    mapping keeps line numbers and notes its duplicate keys."""

    def __init__(self, stream):
        super().__init__(stream)
        self.duplicates: list[tuple[int, Any]] = []  # (line, key) of keys seen twice in one mapping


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
            try:
                hash(key)
            except TypeError:
                raise yaml.constructor.ConstructorError(
                    None, None, f"a key must be a name or a number, got {_short(key)}", key_node.start_mark
                ) from None
            if key in out:
                loader.duplicates.append((key_node.start_mark.line + 1, key))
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


def _short(value: Any) -> str:
    """A user's value for a message: a scalar's repr up to MAX_SHOWN characters, else its kind.

    Never repr() a container: an alias bomb expands to gigabytes."""
    if isinstance(value, dict):
        return f"a mapping ({getattr(value, 'tag', '') or 'no tag'})"
    if isinstance(value, (list, tuple)):
        return "a list"
    if isinstance(value, int) and not isinstance(value, bool) and abs(value) > 10 ** 30:
        return f"an integer of {len(str(abs(value))) if abs(value) < 10 ** 4000 else 'over 4000'} digits"
    if isinstance(value, (str, bytes, int, float, bool)) or value is None:
        text = repr(value)
        return text if len(text) <= MAX_SHOWN else text[:MAX_SHOWN] + f"... ({len(text)} characters)"
    return f"a {type(value).__name__}"


# YAML 1.1 reads 1e3 (no dot, no sign) as a string; Animal-AI (YamlDotNet, into a float field)
# reads it as a number, so arena files are read as Animal-AI reads them, with a warning
_EXPONENT = re.compile(r"^[-+]?(?:[0-9][0-9_]*)?\.?[0-9_]*[eE][-+]?[0-9]+$")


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

    def warn(self, line: int, what: str, **ctx) -> None:
        warnings.warn(str(self.error(line, what, **ctx)), stacklevel=3)


def _line_of(node: Any, key: str | None, default: int) -> int:
    if isinstance(node, _Node):
        if key is not None and key in node.key_lines:
            return node.key_lines[key]
        return node.line or default
    return getattr(node, "line", default) or default


def _exponent_string(value: Any) -> float | None:
    if not (isinstance(value, str) and len(value) < 40 and _EXPONENT.match(value)):
        return None
    try:
        return float(value.replace("_", ""))
    except ValueError:  # "e3", ".e3"
        return None


def _number(value: Any, where: _Where, line: int, **ctx) -> float:
    number = _exponent_string(value)
    if number is not None:
        if math.isfinite(number):
            where.warn(line, f"read {value!r} as the number {number:g} (YAML 1.1 reads an exponent without a "
                             "dot as a string; write 1.0e+3 to be portable)", **ctx)
        value = number
    if isinstance(value, bool) or not isinstance(value, (int, float)):
        raise where.error(line, f"expected a number, got {_short(value)}", **ctx)
    try:
        number = float(value)
    except OverflowError:
        raise where.error(line, f"number too large: {_short(value)}", **ctx) from None
    if not math.isfinite(number):
        raise where.error(line, f"expected a finite number, got {_short(value)}", **ctx)
    return number


def _components(value: Any, tag: str, keys: str, where: _Where, line: int, **ctx) -> tuple[list[float], int]:
    """The numbers of a ``!Vector3`` / ``!RGB`` mapping (missing keys are 0) and its line."""
    braces = ", ".join(f"{k}: .." for k in keys)
    if not isinstance(value, _Node) or value.tag not in (tag, ""):
        raise where.error(line, f"expected {tag} {{{braces}}}, got {_short(value)}", **ctx)
    line = value.line or line
    unknown = set(value) - set(keys)
    if unknown:
        raise where.error(line, f"{tag} has unknown keys {sorted(map(_short, unknown))}; expected {', '.join(keys)}", **ctx)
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
        raise where.error(line, f"expected a list, got {_short(value)}", **ctx)
    return value


# Fields an !Item may carry that this engine reads; others (symbolNames, spawner
# settings, ...) belong to object types outside the catalogue and are ignored.
_ITEM_FIELDS = {"name", "positions", "rotations", "sizes", "colors"}


def _item(node: Any, where: _Where, arena: int, index: int, lenient: bool) -> Item | None:
    line = _line_of(node, None, 0)
    if not isinstance(node, _Node) or node.tag not in ("!Item", ""):
        raise where.error(line, f"expected an !Item mapping, got {_short(node)}", arena=arena, item=index)
    if "name" not in node:
        raise where.error(line, "missing 'name' (the object type)", arena=arena, item=index)
    raw_name = node["name"]
    if not isinstance(raw_name, str):
        raise where.error(_line_of(node, "name", line), f"expected an object type name, got {_short(raw_name)}",
                          arena=arena, item=index, field_name="name")
    name = canonical_name(raw_name)
    label = f"{index} ({raw_name if len(raw_name) <= MAX_SHOWN else _short(raw_name)})"
    if name is None:
        message = (f"unknown object type {_short(raw_name)}; supported types: {', '.join(supported_names())}")
        if lenient:
            warnings.warn(f"{where.path}:{_line_of(node, 'name', line)}: arena {arena}, item {index}: "
                          f"skipping unknown object type {_short(raw_name)} (--lenient)", stacklevel=2)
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
        raise where.error(line, f"expected an !Arena mapping, got {_short(node)}", arena=index)
    key, t = _first(node, "timeLimit", "t")
    time_limit = 0
    if key is not None:
        tl = _number(t, where, _line_of(node, key, line), arena=index, field_name=key)
        if tl < 0 or tl != int(tl):
            raise where.error(_line_of(node, key, line), f"expected a whole number of steps >= 0, got {_short(t)}",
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
            raise where.error(_line_of(node, "blackouts", line), f"expected whole frame numbers, got {_short(b)}",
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
    """Parse and validate the text of an Animal-AI arena file.

    Raises ArenaFileError for every malformed file; warns (``warnings.warn``) on
    what Animal-AI accepts but is likely a mistake: duplicate keys, positions
    outside the arena or under the floor, exponents YAML 1.1 reads as strings."""
    where = _Where(path)
    size = len(text.encode("utf-8", "surrogatepass"))
    if size > MAX_FILE_BYTES:
        raise where.error(0, f"file too large: {size:,} bytes, the limit is {MAX_FILE_BYTES:,} "
                             "(sipp_pomdp.arena.config.MAX_FILE_BYTES)")
    try:
        root, duplicates = _load_yaml(text, where)
        for line, key in duplicates:
            where.warn(line, f"duplicate key {_short(key)}: the last one wins, the earlier ones are ignored")
        config = _config(root, where, path, lenient)
    except RecursionError:
        raise where.error(0, "nested too deeply") from None
    except MemoryError:
        raise where.error(0, "too large to hold in memory") from None
    _check_buildable(config)
    return config


def _load_yaml(text: str, where: _Where):
    loader = _ArenaLoader(text)
    try:
        return loader.get_single_data(), loader.duplicates
    except yaml.MarkedYAMLError as exc:
        mark = exc.problem_mark or exc.context_mark
        line = mark.line + 1 if mark else 0
        problem = exc.problem or str(exc)
        if "could not determine a constructor for the tag" in problem:
            problem += " (known tags: !ArenaConfig, !Arena, !Item, !Vector3, !RGB)"
        raise where.error(line, f"invalid YAML: {problem}") from None
    except yaml.YAMLError as exc:
        raise where.error(0, f"invalid YAML: {str(exc).splitlines()[0][:200]}") from None
    except (ValueError, OverflowError) as exc:  # e.g. a timestamp like 2020-13-45
        raise where.error(0, f"invalid YAML value: {str(exc)[:200]}") from None
    finally:
        loader.dispose()


def _config(root: Any, where: _Where, path: str, lenient: bool) -> ArenaConfig:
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
            raise where.error(_line_of(arenas_node, key, 0), f"expected an arena number 0, 1, ..., got {_short(key)}")
        arenas.append(_arena(node, key, where, lenient))
    if not arenas:
        raise where.error(_line_of(root, "arenas", root.line), "the file defines no arenas")
    arenas.sort(key=lambda a: a.index)
    options = {k: v for k, v in root.items() if k not in ("arenas",)}
    randomize = options.pop("randomizeArenas", False)
    if not isinstance(randomize, bool):
        raise where.error(_line_of(root, "randomizeArenas", root.line), f"expected true or false, got {_short(randomize)}",
                          field_name="randomizeArenas")
    return ArenaConfig(path=path, arenas=tuple(arenas), randomize_arenas=randomize, options=options)


def _check_buildable(config: ArenaConfig) -> None:
    """What ``layout_arena`` and MuJoCo would fail on, as ArenaFileErrors naming file and line
    (so ``arena check`` catches it); warns on positions outside the arena or under the floor."""
    for arena in config.arenas:
        agents = [it for it in arena.items if it.name == "Agent"]
        if len(agents) > 1:
            raise ArenaFileError(f"{config.path}:{agents[1].line}: arena {arena.index}: {len(agents)} Agent "
                                 "items; expected at most one")
        geoms = sum(GEOMS_PER_OBJECT.get(it.name, 1) * it.copies for it in arena.items if it.name != "Agent")
        if geoms > MAX_GEOMS:
            raise ArenaFileError(f"{config.path}:{arena.line}: arena {arena.index}: its objects need {geoms:,} "
                                 f"MuJoCo geoms; the limit is {MAX_GEOMS:,} (MuJoCo runs out of memory beyond it)")
        _check_overlaps(config, arena)
        for j, item in enumerate(arena.items):
            for k, p in enumerate(item.positions):
                outside = [f"{axis}={v:g}" for axis, v in (("x", p.x), ("z", p.z))
                           if v != RANDOM and not 0 <= v <= ARENA_SIZE]
                if p.y != RANDOM and p.y < 0:
                    outside.append(f"y={p.y:g} (under the floor)")
                if outside:
                    warnings.warn(f"{config.path}:{item.line}: arena {arena.index}, item {j} ({item.source_name or item.name}), "
                                  f"position {k}: outside the {ARENA_SIZE:g}x{ARENA_SIZE:g} arena: "
                                  f"{', '.join(outside)}", stacklevel=3)


def _check_overlaps(config: ArenaConfig, arena: Arena) -> None:
    """Refuse an arena whose objects placed as written overlap so much that their contacts could
    need more than OVERLAP_MEMORY_LIMIT of MuJoCo memory. Only those objects can overlap (a drawn
    position is drawn again while it overlaps); a size left to chance counts at its largest."""
    fixed = []
    for i, item in enumerate(arena.items):
        spec = CATALOGUE.get(item.name)
        if spec is None:
            continue  # --lenient skips it
        for k in range(item.copies):
            position = item.positions[k].as_tuple() if k < len(item.positions) else (RANDOM,) * 3
            rotation = item.rotations[k] if k < len(item.rotations) else RANDOM
            if RANDOM in position or rotation == RANDOM:
                continue
            given = item.sizes[k].as_tuple() if k < len(item.sizes) else (RANDOM,) * 3
            size = spec.fixed_size or spec.clamp_size(tuple(hi if v == RANDOM else v
                                                            for v, hi in zip(given, spec.size_max)))
            if spec.is_goal:
                size = (size[0],) * 3
            fixed.append(Placed(item.name, position, rotation, size, (0.0, 0.0, 0.0), i, k))
    pairs = overlapping_geom_pairs(fixed)
    need = overlap_memory(pairs.sum())
    if need > OVERLAP_MEMORY_LIMIT:
        item = arena.items[fixed[int(np.argmax(pairs))].item_index]
        raise ArenaFileError(
            f"{config.path}:{arena.line}: arena {arena.index}: objects placed as written overlap: {int(pairs.sum()):,} "
            f"pairs of geoms inside one another (most of them with the {item.source_name or item.name} of line "
            f"{item.line}), "
            f"whose contacts could need {need / 2**30:.1f} GiB of MuJoCo memory; the limit is "
            f"{OVERLAP_MEMORY_LIMIT / 2**30:g} GiB: move them apart, or leave their positions to chance (-1)")


def load_arena_config(path: str | Path, *, lenient: bool = False) -> ArenaConfig:
    """Read and validate an arena file; raises ArenaFileError with file and line."""
    path = Path(path)
    try:
        if path.stat().st_size > MAX_FILE_BYTES:
            raise ArenaFileError(f"{path}: file too large: {path.stat().st_size:,} bytes, the limit is "
                                 f"{MAX_FILE_BYTES:,} (sipp_pomdp.arena.config.MAX_FILE_BYTES)")
        text = path.read_text(encoding="utf-8")
    except FileNotFoundError:
        raise ArenaFileError(f"{path}: no such arena file") from None
    except IsADirectoryError:
        raise ArenaFileError(f"{path}: is a folder, not an arena file") from None
    except UnicodeDecodeError as exc:
        raise ArenaFileError(f"{path}: not a UTF-8 text file ({exc.reason} at byte {exc.start})") from None
    except OSError as exc:
        raise ArenaFileError(f"{path}: cannot read: {exc.strerror or exc}") from None
    return parse_arena_config(text, str(path), lenient=lenient)


__all__ = ["ArenaFileError", "Vector3", "RGB", "Item", "Arena", "ArenaConfig", "RANDOM",
           "parse_arena_config", "load_arena_config", "CATALOGUE"]
