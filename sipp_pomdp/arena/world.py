"""Assemble one arena layout into a compiled MuJoCo model.

The floor, the four outer walls, the lights, the overhead camera and the agent
come with every arena; every other object comes from its builder. The result
is a ``World``: the model and the indices the env needs (agent joints, goals,
zones), so the env never searches the model by name while stepping.
"""

from __future__ import annotations

import math
from dataclasses import dataclass, field

import mujoco
import numpy as np

from sipp_pomdp.arena.builders import BUILDERS, bounce_velocity, mujoco_pos
from sipp_pomdp.arena.catalogue import CATALOGUE
from sipp_pomdp.arena.layout import ARENA_SIZE, Placed, goal_diameter
from sipp_pomdp.arena import look

TIMESTEP = 0.005  # physics seconds per mj_step
FRAME_SUBSTEPS = 4  # mj_step calls per frame: one frame is 0.02 s (Unity's fixed update)
AGENT_RADIUS = 0.5
AGENT_MASS = 1.0
AGENT_SPEED = 10.0  # units per second when moving forward
AGENT_TURN_RATE = math.radians(300.0)  # radians per second
AGENT_KV = 15.0  # velocity-servo gain (N per unit/s); with the force limit it makes heavy loads slow to accelerate
AGENT_FORCE = 60.0  # the agent's force limit (N)
FLOOR_FRICTION = 0.4
EYE_HEIGHT = 0.2  # camera above the ball's centre
EYE_FORWARD = 0.25
FOVY = 60.0
OUTER_WALL_HEIGHT = 10.0
MAX_RENDER_SIZE = 1024  # largest offscreen image (overhead views for videos)

AGENT_GEOM_GROUP = 3  # the eye camera does not draw the agent's own ball (its eye is inside it)
HIDDEN_GEOM_GROUP = 5  # collision-only geoms (the floor plane): no view draws them
FLOOR_VISUAL_HALF = 0.05  # half thickness of the box that draws the floor

# Camera frame for a body looking along +x with +z up: camera x = -y, y = +z, -z = +x.
_EYE_QUAT = [0.5, 0.5, -0.5, -0.5]


@dataclass(frozen=True)
class Goal:
    type: str
    body: int
    radius: float
    reward: float  # Animal-AI reward: +size for good goals, -size for bad
    ends_episode: bool
    multi: bool


@dataclass(frozen=True)
class Zone:
    type: str
    centre: tuple[float, float]  # MuJoCo (x, y)
    half: tuple[float, float]  # half width, half depth in the zone's frame
    yaw: float  # radians


@dataclass
class World:
    model: mujoco.MjModel
    agent_qpos: np.ndarray  # qpos indices of slide x, y, z, yaw
    agent_qvel: np.ndarray
    agent_body: int
    goals: list[Goal]
    zones: list[Zone]
    bounce: list[tuple[int, np.ndarray]] = field(default_factory=list)  # (qvel address, initial velocity)
    objects: list[Placed] = field(default_factory=list)
    eye_camera: int = 0
    overhead_camera: int = 1


def _add_agent(world_body, agent: Placed):
    x, y, z = agent.position
    body = world_body.add_body(name="agent", pos=[x, z, y + AGENT_RADIUS])
    for axis, jname in (([1, 0, 0], "agent_x"), ([0, 1, 0], "agent_y"), ([0, 0, 1], "agent_z")):
        body.add_joint(name=jname, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis)
    body.add_joint(name="agent_yaw", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    # Frictionless contact (condim 1, priority over everything): the agent glides,
    # climbs ramps by its push alone, and the velocity servo does all the braking.
    body.add_geom(name="agent_ball", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[AGENT_RADIUS, 0, 0],
                  mass=AGENT_MASS, rgba=[0.25, 0.35, 0.8, 1], condim=1, priority=1, group=AGENT_GEOM_GROUP)
    body.add_camera(name="eye", pos=[EYE_FORWARD, 0, EYE_HEIGHT], quat=_EYE_QUAT, fovy=FOVY)
    return body


def _add_actuators(spec):
    for joint, kv, force in (("agent_x", AGENT_KV, AGENT_FORCE), ("agent_y", AGENT_KV, AGENT_FORCE),
                             ("agent_yaw", 5.0, 0.0)):
        act = spec.add_actuator(name=f"move_{joint}", target=joint, trntype=mujoco.mjtTrn.mjTRN_JOINT)
        act.set_to_velocity(kv=kv)
        if force:
            act.forcelimited = mujoco.mjtLimited.mjLIMITED_TRUE
            act.forcerange = [-force, force]


def _add_materials(spec, floor_texture: bool):
    """The materials the shell and the builders refer to by name."""
    spec.add_material(name=look.UNLIT_MATERIAL, emission=look.UNLIT_EMISSION, specular=0.0, shininess=0.0)
    spec.add_material(name=look.OUTER_WALL_MATERIAL, emission=look.OUTER_WALL_EMISSION, specular=0.0)
    if floor_texture:
        tex = look.sand_texture()
        texture = spec.add_texture(name=look.FLOOR_TEXTURE, type=mujoco.mjtTexture.mjTEXTURE_2D,
                                   width=tex.shape[1], height=tex.shape[0], nchannel=3)
        texture.data = tex.tobytes()
        mat = spec.add_material(name=look.FLOOR_MATERIAL, specular=0.0, texuniform=True,
                                texrepeat=[1 / look.FLOOR_TILE, 1 / look.FLOOR_TILE])
        mat.textures[mujoco.mjtTextureRole.mjTEXROLE_RGB] = look.FLOOR_TEXTURE


def _add_arena_shell(spec, world_body, floor_texture: bool):
    half = ARENA_SIZE / 2
    _add_materials(spec, floor_texture)
    # The floor collides as a plane but is drawn as a thin box: on Mesa's llvmpipe MuJoCo's
    # drawing of a plane geom costs ~90% of an 84x84 frame (3.6 of 4.0 ms, whatever the
    # resolution), a box of the same extent almost nothing, and they look the same.
    world_body.add_geom(name="floor", type=mujoco.mjtGeom.mjGEOM_PLANE, size=[half + 1, half + 1, 0.1],
                        pos=[half, half, 0], group=HIDDEN_GEOM_GROUP,
                        friction=[FLOOR_FRICTION, 0.005, 0.0001], castshadow=False)
    world_body.add_geom(name="floor_visual", type=mujoco.mjtGeom.mjGEOM_BOX, size=[half + 1, half + 1, FLOOR_VISUAL_HALF],
                        pos=[half, half, -FLOOR_VISUAL_HALF], contype=0, conaffinity=0,
                        castshadow=False,  # no shadow acne
                        **({"material": look.FLOOR_MATERIAL} if floor_texture else {"rgba": [*look.FLOOR_RGB, 1.0]}))
    h = OUTER_WALL_HEIGHT / 2
    for i, (pos, size) in enumerate([
        ([half, -0.5, h], [half + 1, 0.5, h]), ([half, ARENA_SIZE + 0.5, h], [half + 1, 0.5, h]),
        ([-0.5, half, h], [0.5, half, h]), ([ARENA_SIZE + 0.5, half, h], [0.5, half, h]),
    ]):
        world_body.add_geom(name=f"outer_wall_{i}", type=mujoco.mjtGeom.mjGEOM_BOX, size=size, pos=pos,
                            rgba=list(look.OUTER_WALL_RGBA), material=look.OUTER_WALL_MATERIAL)
    world_body.add_light(name="sun", pos=[half, half, 40], dir=list(look.SUN_DIR),
                         type=mujoco.mjtLightType.mjLIGHT_DIRECTIONAL, castshadow=False,
                         diffuse=[look.SUN_DIFFUSE] * 3, ambient=[0.0, 0.0, 0.0])
    cam = world_body.add_camera(name="overhead", pos=[half, half, 60], quat=[1, 0, 0, 0], fovy=ARENA_SIZE + 1)
    cam.proj = mujoco.mjtProjection.mjPROJ_ORTHOGRAPHIC
    spec.add_texture(name="sky", type=mujoco.mjtTexture.mjTEXTURE_SKYBOX, builtin=mujoco.mjtBuiltin.mjBUILTIN_GRADIENT,
                     rgb1=[0.55, 0.7, 0.9], rgb2=[0.2, 0.3, 0.45], width=32, height=32)


def _configure(spec, quality: str):
    spec.option.timestep = TIMESTEP
    spec.option.gravity = [0, 0, -9.81]
    vis = spec.visual
    vis.global_.offwidth = MAX_RENDER_SIZE
    vis.global_.offheight = MAX_RENDER_SIZE
    vis.map.znear = 0.003  # times the model extent: ~0.1 units, inside the agent's ball
    vis.headlight.ambient = [look.HEADLIGHT_AMBIENT] * 3
    vis.headlight.diffuse = [look.HEADLIGHT_DIFFUSE] * 3
    vis.headlight.specular = [0.0, 0.0, 0.0]
    if quality == "fast":
        vis.quality.shadowsize = 0
        vis.quality.offsamples = 0
    else:  # "high": shadows and 4x multisampling, for videos and figures
        vis.quality.shadowsize = 4096
        vis.quality.offsamples = 4
        vis.map.shadowclip = 0.8  # the shadow map covers the arena, no more
    spec.stat.extent = ARENA_SIZE
    spec.stat.center = [ARENA_SIZE / 2, ARENA_SIZE / 2, 0]


def build_world(agent: Placed, objects: list[Placed], quality: str = "fast",
                floor_texture: bool | None = None) -> World:
    """The compiled arena; ``floor_texture`` None takes ``look.FLOOR_TEXTURED``."""
    spec = mujoco.MjSpec()
    spec.modelname = "arena"
    _configure(spec, quality)
    wb = spec.worldbody
    _add_arena_shell(spec, wb, look.FLOOR_TEXTURED if floor_texture is None else floor_texture)
    if quality == "high":
        spec.lights[0].castshadow = True
    _add_agent(wb, agent)
    _add_actuators(spec)

    goals_spec, zones, bounce_specs = [], [], []
    for n, obj in enumerate(objects):
        name = f"{obj.type}_{n}"
        BUILDERS[obj.type](wb, spec, obj, name)
        kind = CATALOGUE[obj.type].kind
        if kind == "goal":
            size = goal_diameter(obj)
            good = obj.type.startswith("GoodGoal")
            multi = "Multi" in obj.type
            goals_spec.append((name, obj.type, size / 2, size if good else -size, not multi, multi))
            if obj.type.endswith("Bounce"):
                bounce_specs.append((name, bounce_velocity(obj)))
        elif kind == "zone":
            pos = mujoco_pos(obj)
            zones.append(Zone(obj.type, (pos[0], pos[1]), (obj.size[0] / 2, obj.size[2] / 2),
                              math.radians(-obj.rotation)))

    model = spec.compile()
    jid = [model.joint(j).id for j in ("agent_x", "agent_y", "agent_z", "agent_yaw")]
    goals = [Goal(t, model.body(name).id, r, rew, ends, multi) for name, t, r, rew, ends, multi in goals_spec]
    bounce = [(int(model.jnt_dofadr[model.joint(f"{name}_free").id]), v) for name, v in bounce_specs]
    return World(
        model=model,
        agent_qpos=np.array([model.jnt_qposadr[j] for j in jid]),
        agent_qvel=np.array([model.jnt_dofadr[j] for j in jid]),
        agent_body=model.body("agent").id,
        goals=goals,
        zones=zones,
        bounce=bounce,
        objects=list(objects),
        eye_camera=model.camera("eye").id,
        overhead_camera=model.camera("overhead").id,
    )


def initial_yaw(agent: Placed) -> float:
    """MuJoCo yaw (counter-clockwise from +x) of an Animal-AI rotation (clockwise from +z)."""
    return math.radians(90.0 - agent.rotation)
