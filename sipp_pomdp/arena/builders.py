"""One small builder per object type: a placed object to MuJoCo bodies and geoms.

Each builder receives the world body of an ``mujoco.MjSpec``, one ``Placed``
object (Animal-AI coordinates) and its type's catalogue row (colour, mass,
whether it bounces), and adds that object, in the style of dm_control's
composer entities: the object owns its geoms, no global state. The catalogue
names each type's builder; nothing here reads an object's name.
Animal-AI is y-up and left-handed; MuJoCo is z-up: (x, y, z) -> (x, z, y), and a
rotation of r degrees clockwise seen from above is a yaw of -r. In a body's
local frame x is the object's width, y its depth (Animal-AI z) and z its height.

MuJoCo collides a mesh by its convex hull, so hollow and concave objects are
made of several convex geoms.
"""

from __future__ import annotations

import math

import mujoco
import numpy as np

from sipp_pomdp.arena.look import UNLIT_MATERIAL
from sipp_pomdp.arena.objects import ObjectType, Placed

BOX = mujoco.mjtGeom.mjGEOM_BOX
SPHERE = mujoco.mjtGeom.mjGEOM_SPHERE
MESH = mujoco.mjtGeom.mjGEOM_MESH

TUNNEL_SEGMENTS = 20
TUNNEL_THICKNESS = 0.2
TUNNEL_OPEN_FLOOR_DEG = 30.0  # segments within this angle of the bottom are left out: the floor is the arena's

BLOCK_FRICTION = [0.4, 0.005, 0.0001]

BOUNCE_SPEED = 4.0  # units per second, along the goal's facing direction


def mujoco_pos(obj: Placed, lift: float = 0.0) -> list[float]:
    x, y, z = obj.position
    return [x, z, y + lift]


def yaw_quat(rotation_deg: float) -> list[float]:
    half = math.radians(-rotation_deg) / 2
    return [math.cos(half), 0.0, 0.0, math.sin(half)]


def goal_diameter(obj: Placed) -> float:
    """Goals are spheres whose diameter is the size's x (Animal-AI scales them uniformly)."""
    return obj.size[0]


def _rgba(obj: Placed, row: ObjectType) -> list[float]:
    """The row's fixed colour, else the item's own with the row's alpha."""
    return list(row.rgba) if row.rgba is not None else [*obj.color, row.alpha]


def _body(world, obj: Placed, name: str, lift: float = 0.0):
    return world.add_body(name=name, pos=mujoco_pos(obj, lift), quat=yaw_quat(obj.rotation))


def _box(body, half, pos=(0, 0, 0), rgba=(1, 1, 1, 1), **kw):
    return body.add_geom(type=BOX, size=list(half), pos=list(pos), rgba=list(rgba), **kw)


# --------------------------------------------------------------------------- static


def build_wall(world, spec, obj: Placed, row: ObjectType, name: str):
    w, h, d = obj.size
    body = _body(world, obj, name)
    _box(body, (w / 2, d / 2, h / 2), (0, 0, h / 2), _rgba(obj, row))
    return body


def build_ramp(world, spec, obj: Placed, row: ObjectType, name: str):
    """A wedge rising along its depth: low at the front (+z at rotation 0), high at the back."""
    w, h, d = obj.size
    verts = [
        -w / 2, -d / 2, 0, w / 2, -d / 2, 0, -w / 2, d / 2, 0, w / 2, d / 2, 0,  # base
        -w / 2, -d / 2, h, w / 2, -d / 2, h,  # top edge at the back
    ]
    mesh_name = f"{name}_mesh"
    spec.add_mesh(name=mesh_name, uservert=verts)
    body = _body(world, obj, name)
    body.add_geom(type=MESH, meshname=mesh_name, rgba=_rgba(obj, row))
    return body


def _tunnel_segments(w: float, h: float):
    """(centre_x, centre_z, length, tilt) of the box segments of an elliptic tube."""
    a, b = w / 2, h / 2
    segs = []
    step = 2 * math.pi / TUNNEL_SEGMENTS
    for i in range(TUNNEL_SEGMENTS):
        phi0 = -math.pi / 2 + i * step
        phi1 = phi0 + step
        mid = (phi0 + phi1) / 2
        if abs(math.degrees(mid + math.pi / 2)) < TUNNEL_OPEN_FLOOR_DEG or \
                abs(math.degrees(mid - 1.5 * math.pi)) < TUNNEL_OPEN_FLOOR_DEG:
            continue
        p0 = np.array([a * math.cos(phi0), b + b * math.sin(phi0)])
        p1 = np.array([a * math.cos(phi1), b + b * math.sin(phi1)])
        c = (p0 + p1) / 2
        dvec = p1 - p0
        length = float(np.linalg.norm(dvec))
        outward = np.array([math.cos(mid) / a, math.sin(mid) / b])
        outward /= np.linalg.norm(outward)
        c = c + outward * TUNNEL_THICKNESS / 2
        segs.append((float(c[0]), float(c[1]), length * 1.05, math.atan2(-dvec[1], dvec[0])))
    return segs


def build_tunnel(world, spec, obj: Placed, row: ObjectType, name: str):
    """A hollow tube lying along its depth, open at both ends, walls solid."""
    w, h, d = obj.size
    body = _body(world, obj, name)
    for cx, cz, length, tilt in _tunnel_segments(w, h):
        quat = [math.cos(tilt / 2), 0.0, math.sin(tilt / 2), 0.0]
        _box(body, (length / 2, d / 2, TUNNEL_THICKNESS / 2), (cx, 0, cz), _rgba(obj, row), quat=quat)
    return body


def build_zone(world, spec, obj: Placed, row: ObjectType, name: str):
    """A flat floor marking; it never collides, the env tests the agent's footprint."""
    w, _, d = obj.size
    body = _body(world, obj, name)
    _box(body, (w / 2, d / 2, 0.005), (0, 0, 0.005), _rgba(obj, row), contype=0, conaffinity=0,
         castshadow=False)
    return body


# --------------------------------------------------------------------------- movable


def _movable_body(world, obj: Placed, name: str):
    body = _body(world, obj, name)
    body.add_freejoint(name=f"{name}_free")
    return body


def build_block(world, spec, obj: Placed, row: ObjectType, name: str):
    w, h, d = obj.size
    body = _movable_body(world, obj, name)
    _box(body, (w / 2, d / 2, h / 2), (0, 0, h / 2), _rgba(obj, row), density=row.mass / (w * h * d),
         friction=BLOCK_FRICTION)
    return body


def _boxes_body(world, obj: Placed, row: ObjectType, name: str, parts):
    """A movable body made of boxes given as (centre, half extents) in its local frame; the row's
    mass is spread over them by volume."""
    body = _movable_body(world, obj, name)
    volume = sum(8 * hx * hy * hz for _, (hx, hy, hz) in parts)
    for centre, half in parts:
        _box(body, half, centre, _rgba(obj, row), density=row.mass / volume, friction=BLOCK_FRICTION)
    return body


def build_u_block(world, spec, obj: Placed, row: ObjectType, name: str):
    """A U seen from above: two arms along the depth joined by a bar at the back."""
    w, h, d = obj.size
    t = w / 4
    return _boxes_body(world, obj, row, name, [
        ((-w / 2 + t / 2, 0, h / 2), (t / 2, d / 2, h / 2)),
        ((w / 2 - t / 2, 0, h / 2), (t / 2, d / 2, h / 2)),
        ((0, -d / 2 + t / 2, h / 2), (w / 2 - t, t / 2, h / 2)),
    ])


def build_l_block(world, spec, obj: Placed, row: ObjectType, name: str, mirror: float = 1.0):
    """An L seen from above: a long arm along the depth and a foot at the back."""
    w, h, d = obj.size
    t = w / 3
    return _boxes_body(world, obj, row, name, [
        ((mirror * (-w / 2 + t / 2), 0, h / 2), (t / 2, d / 2, h / 2)),
        ((mirror * t / 2, -d / 2 + t / 2, h / 2), (w / 2 - t / 2, t / 2, h / 2)),
    ])


def build_j_block(world, spec, obj: Placed, row: ObjectType, name: str):
    return build_l_block(world, spec, obj, row, name, mirror=-1.0)


def build_hollow_box(world, spec, obj: Placed, row: ObjectType, name: str):
    """Four walls with no top or bottom."""
    w, h, d = obj.size
    t = 0.1 * min(w, d)
    return _boxes_body(world, obj, row, name, [
        ((-w / 2 + t / 2, 0, h / 2), (t / 2, d / 2, h / 2)),
        ((w / 2 - t / 2, 0, h / 2), (t / 2, d / 2, h / 2)),
        ((0, -d / 2 + t / 2, h / 2), (w / 2 - t, t / 2, h / 2)),
        ((0, d / 2 - t / 2, h / 2), (w / 2 - t, t / 2, h / 2)),
    ])


# --------------------------------------------------------------------------- goals


def build_goal(world, spec, obj: Placed, row: ObjectType, name: str):
    """A sphere resting on its base; bouncing goals are free, frictionless and elastic."""
    r = goal_diameter(obj) / 2
    body = _body(world, obj, name, lift=r)
    if row.bounces:
        body.add_freejoint(name=f"{name}_free")
    body.add_geom(
        type=SPHERE, size=[r, 0, 0], rgba=_rgba(obj, row), material=UNLIT_MATERIAL, castshadow=False,
        **({"condim": 1, "priority": 2, "solref": [-20000.0, -0.0], "density": row.density} if row.bounces else {}),
    )
    return body


def bounce_velocity(obj: Placed) -> np.ndarray:
    """World-frame initial velocity of a bouncing goal: along its facing direction."""
    r = math.radians(obj.rotation)
    return np.array([math.sin(r), math.cos(r), 0.0]) * BOUNCE_SPEED
