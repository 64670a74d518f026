"""From an arena's items to placed objects: draw what is random, drop what overlaps.

Animal-AI semantics (ARENAS.md): an item spawns as many copies as its longest
list; a missing value, or -1 in a component, is drawn at random within the
object's size range and the arena; a randomly placed object that would overlap
one placed before it is tried again (20 times) and then dropped; the agent is
always placed first. Everything here is in Animal-AI coordinates (y up).
"""

from __future__ import annotations

import math
import warnings
from dataclasses import dataclass

import numpy as np

from sipp_pomdp.arena.builders import goal_diameter  # noqa: F401 - world.py and tests take it from here
from sipp_pomdp.arena.catalogue import CATALOGUE
from sipp_pomdp.arena.config import RANDOM, Arena, ArenaConfig, ArenaFileError, Item

ARENA_SIZE = 40.0
PLACEMENT_TRIES = 20
# MuJoCo's default arena memory holds ~1,750 geoms here (2,000 fixed walls die in
# mj_broadphase with "mj_stackAlloc: out of memory"), so an arena may ask for this many
MAX_GEOMS = 1500
# geoms each object type builds (its catalogue row's; pinned by a test)
GEOMS_PER_OBJECT = {name: row.geoms for name, row in CATALOGUE.items()}
# Objects placed inside one another (Animal-AI places fully specified objects as written) touch
# with many contacts at once, which MuJoCo's default constraint memory does not hold (100
# HeavyBlocks at one spot: 20,201 contacts, 71 MiB; the default is 57 MiB). The world adds this
# much memory per overlapping pair of geoms: a pair makes at most 8 contacts (box-box), and a
# contact with its 4 pyramidal constraint rows took 1.8-6.3 KiB of MuJoCo's arena in piles of
# every movable type (3.6 KiB for the HeavyBlocks). MuJoCo only touches the pages it uses, so
# the bound costs address space, not memory.
CONTACTS_PER_GEOM_PAIR = 8
BYTES_PER_CONTACT = 8 * 2**10
OVERLAP_MEMORY_LIMIT = 2**30  # what check accepts for the objects placed as written: 16,384 overlapping geom pairs


def check_buildable(config: ArenaConfig) -> None:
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


def overlapping_geom_pairs(objects: list[Placed]) -> np.ndarray:
    """For each object, the pairs of geoms it makes with the objects it overlaps (their boxes, as
    placement tests them), counting only pairs that can collide: one of the two moves (two fixed
    objects never collide with each other), and zones never do. Each pair counts once, at a
    moving object of the two."""
    out = np.zeros(len(objects), dtype=np.int64)
    solid = [n for n, o in enumerate(objects) if not CATALOGUE[o.type].is_zone]
    moves = np.array([CATALOGUE[objects[n].type].moves for n in solid], dtype=bool)
    movers = np.flatnonzero(moves)
    if not len(movers):
        return out
    box = np.empty((len(solid), 6))
    for row, n in enumerate(solid):
        o = objects[n]
        hx, hz = footprint_half_extents(o.type, o.size, o.rotation)
        x, y, z = o.position
        box[row] = (x - hx, z - hz, y, x + hx, z + hz, y + max(o.height, 1e-3))
    lo, hi = box[:, :3], box[:, 3:]
    overlap = ((lo[movers, None] < hi[None]) & (lo[None] < hi[movers, None])).all(axis=2)  # movers x solid
    columns = np.arange(len(solid))
    overlap &= ~(moves[None] & (columns[None] <= movers[:, None]))  # itself, and two movers' pair once
    geoms = np.array([GEOMS_PER_OBJECT[objects[n].type] for n in solid], dtype=np.int64)
    out[np.array(solid)[movers]] = (overlap * geoms[None]).sum(axis=1) * geoms[movers]
    return out


def overlap_memory(geom_pairs: int) -> int:
    """Bytes of MuJoCo memory for the contacts of ``geom_pairs`` overlapping pairs of geoms."""
    return int(geom_pairs) * CONTACTS_PER_GEOM_PAIR * BYTES_PER_CONTACT


@dataclass(frozen=True)
class Placed:
    """One object copy with every value decided."""

    type: str
    position: tuple[float, float, float]  # Animal-AI (x, y, z): footprint centre, base height
    rotation: float  # degrees, clockwise seen from above; 0 faces +z
    size: tuple[float, float, float]
    color: tuple[float, float, float]  # 0..1
    item_index: int
    copy_index: int

    @property
    def height(self) -> float:
        return goal_diameter(self) if CATALOGUE[self.type].is_goal else self.size[1]


def footprint_half_extents(obj_type: str, size, rotation: float) -> tuple[float, float]:
    """Half extents in (x, z) of the axis-aligned box around the rotated footprint."""
    if CATALOGUE[obj_type].is_goal or CATALOGUE[obj_type].kind == "agent":
        r = size[0] / 2
        return r, r
    w, d = size[0] / 2, size[2] / 2
    c, s = abs(math.cos(math.radians(rotation))), abs(math.sin(math.radians(rotation)))
    return w * c + d * s, w * s + d * c


def _overlaps(a: Placed, b: Placed) -> bool:
    if CATALOGUE[a.type].is_zone or CATALOGUE[b.type].is_zone:
        return False  # zones are floor markings; objects may stand on them
    ax, az = footprint_half_extents(a.type, a.size, a.rotation)
    bx, bz = footprint_half_extents(b.type, b.size, b.rotation)
    if abs(a.position[0] - b.position[0]) >= ax + bx or abs(a.position[2] - b.position[2]) >= az + bz:
        return False
    a_lo, a_hi = a.position[1], a.position[1] + max(a.height, 1e-3)
    b_lo, b_hi = b.position[1], b.position[1] + max(b.height, 1e-3)
    return a_lo < b_hi and b_lo < a_hi


def _draw_size(item: Item, k: int, rng: np.random.Generator) -> tuple[float, float, float]:
    spec = CATALOGUE[item.name]
    if spec.fixed_size is not None:
        return spec.fixed_size
    given = item.sizes[k] if k < len(item.sizes) else None
    comps = []
    for axis in range(3):
        lo, hi = spec.size_min[axis], spec.size_max[axis]
        v = None if given is None else given.as_tuple()[axis]
        comps.append(float(rng.uniform(lo, hi)) if v is None or v == RANDOM else v)
    if spec.is_goal:  # spheres: one diameter
        comps = [comps[0]] * 3
    return spec.clamp_size(tuple(comps))


def _draw_color(item: Item, k: int, rng: np.random.Generator) -> tuple[float, float, float]:
    given = item.colors[k] if k < len(item.colors) else None
    comps = []
    for v in (None, None, None) if given is None else (given.r, given.g, given.b):
        comps.append(float(rng.uniform(0, 1)) if v is None or v == RANDOM else v / 255.0)
    return tuple(comps)


def _draw_position(item: Item, k: int, size, rotation: float, rng: np.random.Generator):
    """A position, and whether any part of it was drawn at random."""
    given = item.positions[k] if k < len(item.positions) else None
    hx, hz = footprint_half_extents(item.name, size, rotation)
    x, y, z = (RANDOM, RANDOM, RANDOM) if given is None else given.as_tuple()
    drawn = False
    if x == RANDOM:
        x, drawn = float(rng.uniform(min(hx, ARENA_SIZE / 2), max(ARENA_SIZE - hx, ARENA_SIZE / 2))), True
    if z == RANDOM:
        z, drawn = float(rng.uniform(min(hz, ARENA_SIZE / 2), max(ARENA_SIZE - hz, ARENA_SIZE / 2))), True
    if y == RANDOM:
        y, drawn = 0.0, True  # a random height means standing on the floor
    return (x, y, z), drawn


def _place_copy(item: Item, item_index: int, k: int, placed: list[Placed], rng) -> Placed | None:
    for _ in range(PLACEMENT_TRIES):
        rotation_given = k < len(item.rotations) and item.rotations[k] != RANDOM
        rotation = item.rotations[k] if rotation_given else float(rng.uniform(0, 360))
        size = _draw_size(item, k, rng)
        position, drawn = _draw_position(item, k, size, rotation, rng)
        obj = Placed(item.name, position, rotation, size, _draw_color(item, k, rng), item_index, k)
        if not drawn and rotation_given:
            return obj  # fully specified objects are placed as written
        if not any(_overlaps(obj, other) for other in placed):
            return obj
    return None


def layout_arena(arena: Arena, rng: np.random.Generator) -> tuple[Placed, list[Placed]]:
    """Place the agent first, then every other item in file order.

    Returns the agent and the other objects. An arena without an Agent item gets
    one at a random position (as Animal-AI does).
    """
    agent_items = [(i, it) for i, it in enumerate(arena.items) if it.name == "Agent"]
    if len(agent_items) > 1:
        raise ValueError(f"arena {arena.index} has {len(agent_items)} Agent items; expected at most one")
    placed: list[Placed] = []
    if agent_items:
        agent = _place_copy(agent_items[0][1], agent_items[0][0], 0, placed, rng)
    else:
        agent = _place_copy(Item(name="Agent"), -1, 0, placed, rng)
    placed.append(agent)
    for i, item in enumerate(arena.items):
        if item.name == "Agent":
            continue
        for k in range(item.copies):
            obj = _place_copy(item, i, k, placed, rng)
            if obj is not None:
                placed.append(obj)
    return agent, placed[1:]
