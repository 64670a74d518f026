"""From an arena's items to placed objects: draw what is random, drop what overlaps.

Animal-AI semantics (ARENAS.md): an item spawns as many copies as its longest
list; a missing value, or -1 in a component, is drawn at random within the
object's size range and the arena; a randomly placed object that would overlap
one placed before it is tried again (20 times) and then dropped; the agent is
always placed first. Everything here is in Animal-AI coordinates (y up).
"""

from __future__ import annotations

import numpy as np

from sipp_pomdp.arena.catalogue import CATALOGUE
from sipp_pomdp.arena.config import RANDOM, Arena, Item
from sipp_pomdp.arena.geometry import ARENA_SIZE, footprint_half_extents, overlaps
from sipp_pomdp.arena.objects import Placed

PLACEMENT_TRIES = 20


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
        if not any(overlaps(obj, other) for other in placed):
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
