"""Where placed objects stand and what their overlaps cost: the measures that placement
(layout.py) and the arena file's check (config.py) share.

Everything here is in Animal-AI coordinates (y up).
"""

from __future__ import annotations

import math

import numpy as np

from sipp_pomdp.arena.builders import goal_diameter
from sipp_pomdp.arena.catalogue import CATALOGUE
from sipp_pomdp.arena.objects import Placed

ARENA_SIZE = 40.0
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
        box[row] = (x - hx, z - hz, y, x + hx, z + hz, y + max(object_height(o), 1e-3))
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


def object_height(obj: Placed) -> float:
    """A goal's height is its diameter; anything else's its size's y."""
    return goal_diameter(obj) if CATALOGUE[obj.type].is_goal else obj.size[1]


def footprint_half_extents(obj_type: str, size, rotation: float) -> tuple[float, float]:
    """Half extents in (x, z) of the axis-aligned box around the rotated footprint."""
    if CATALOGUE[obj_type].is_goal or CATALOGUE[obj_type].kind == "agent":
        r = size[0] / 2
        return r, r
    w, d = size[0] / 2, size[2] / 2
    c, s = abs(math.cos(math.radians(rotation))), abs(math.sin(math.radians(rotation)))
    return w * c + d * s, w * s + d * c


def overlaps(a: Placed, b: Placed) -> bool:
    """Whether two placed objects' boxes intersect (zones overlap nothing)."""
    if CATALOGUE[a.type].is_zone or CATALOGUE[b.type].is_zone:
        return False  # zones are floor markings; objects may stand on them
    ax, az = footprint_half_extents(a.type, a.size, a.rotation)
    bx, bz = footprint_half_extents(b.type, b.size, b.rotation)
    if abs(a.position[0] - b.position[0]) >= ax + bx or abs(a.position[2] - b.position[2]) >= az + bz:
        return False
    a_lo, a_hi = a.position[1], a.position[1] + max(object_height(a), 1e-3)
    b_lo, b_hi = b.position[1], b.position[1] + max(object_height(b), 1e-3)
    return a_lo < b_hi and b_lo < a_hi
