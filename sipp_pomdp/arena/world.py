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

from sipp_pomdp.arena.builders import bounce_velocity, goal_diameter, mujoco_pos
from sipp_pomdp.arena.catalogue import CATALOGUE
from sipp_pomdp.arena.geometry import ARENA_SIZE, overlap_memory, overlapping_geom_pairs
from sipp_pomdp.arena.objects import Placed
from sipp_pomdp.arena import look

TIMESTEP = 0.005  # physics seconds per mj_step
FRAME_SUBSTEPS = 4  # mj_step calls per frame
FRAME_SECONDS = TIMESTEP * FRAME_SUBSTEPS  # 0.02 s: Unity's default fixedDeltaTime, one Animal-AI physics frame

# The agent, as Animal-AI's TrainingAgent (Kinds-of-Intelligence-CFI/animal-ai-unity,
# Assets/Scripts/TrainingAgent.cs, MoveAgent) with the values of its prefab
# (Assets/Prefabs/AAI3Agent.prefab: the Agent's SphereCollider, Rigidbody and TrainingAgent fields).
AGENT_RADIUS = 0.5  # AAI3Agent.prefab SphereCollider m_Radius: 0.5
AGENT_MASS = 100.0  # AAI3Agent.prefab Rigidbody m_Mass: 100 (m_Constraints: 112 = rotation frozen)
AGENT_DRAG = 1.2  # AAI3Agent.prefab Rigidbody m_Drag: 1.2
AGENT_SPEED = 30.0  # AAI3Agent.prefab TrainingAgent speed: 30 (the script's default, 25, is overridden)
# MoveAgent: AddForce(dir * speed * 100 * fixedDeltaTime, ForceMode.Acceleration): 60 u/s^2 while grounded.
AGENT_ACCELERATION = AGENT_SPEED * 100.0 * FRAME_SECONDS
QUICK_STOP_RATIO = 0.9  # TrainingAgent quickStopRatio: the no-move action multiplies the velocity by it each frame
AGENT_ROTATION_SPEED = 100.0  # TrainingAgent rotationSpeed: transform.Rotate(up, fixedDeltaTime * 100) = 2 deg a frame
AGENT_TURN_PER_FRAME = math.radians(AGENT_ROTATION_SPEED * FRAME_SECONDS)
# Drag as PhysX applies it (our reading): once per 0.02 s frame, after the forces, v *= 1 - drag * dt
# (0.976). MuJoCo's Euler integrator applies joint damping implicitly, v *= 1 / (1 + h b / m) per
# substep, so the damping b below gives exactly 0.976 per frame of 4 substeps.
DRAG_PER_FRAME = 1.0 - AGENT_DRAG * FRAME_SECONDS
_DRAG_PER_SUBSTEP = DRAG_PER_FRAME ** (1.0 / FRAME_SUBSTEPS)
AGENT_DAMPING = AGENT_MASS * (1.0 / _DRAG_PER_SUBSTEP - 1.0) / TIMESTEP
# ForceMode.Acceleration adds acceleration x dt to the velocity in the frame's solve: the env adds
# that velocity change at once before the frame's substeps, so velocity after each frame is PhysX's
# v' = (v + a dt)(1 - drag dt), and positions lead PhysX's end-of-frame step by under 1%.
AGENT_DV_PER_FRAME = AGENT_ACCELERATION * FRAME_SECONDS  # 1.2 u/s
GROUNDED_SITE_OFFSET = 0.3  # a touch site under the ball's centre: contacts on its lower ~70 degrees count
FLOOR_FRICTION = 0.4
# The observation camera: AAI3Agent.prefab AgentCamMid, at the Agent's centre (m_LocalPosition 0, 0, 0),
# "field of view: 100" with m_FOVAxisMode: 0 (vertical, as MuJoCo's fovy), "near clip plane: 0.01",
# "far clip plane: 70".
EYE_HEIGHT = 0.0  # camera above the ball's centre (0.5 above the floor)
EYE_FORWARD = 0.0
FOVY = 100.0
NEAR_CLIP = 0.01
FAR_CLIP = 70.0  # Unity's; see _configure for the far plane used
OVERHEAD_FAR_CLIP = 120.0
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
    kind: str  # "death_zone" or "hot_zone" (the catalogue row's)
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
    grounded_sensor: int = 0  # sensordata index of the agent's touch sensor
    agent_yaw_adr: int = 0  # qpos index of the agent's yaw
    agent_velocity: slice = field(default_factory=lambda: slice(0, 3))  # qvel indices of its linear velocity (the slide joints' dofs)
    eye_camera: int = 0
    overhead_camera: int = 1

    def step_frame(self, data: mujoco.MjData, move: float, turn: float) -> None:
        """One 0.02 s physics frame of TrainingAgent.MoveAgent with ``move``, ``turn`` in {-1, 0, 1}.

        As MoveAgent: turn 2 degrees at once (rotation is frozen: no angular momentum); only while
        grounded, push along the new heading (move +-1: a velocity change of acceleration x dt) or multiply the velocity by
        quickStopRatio (move 0); then the frame's physics, where drag is the slide joints' damping.
        """
        yaw = data.qpos[self.agent_yaw_adr] + turn * AGENT_TURN_PER_FRAME
        data.qpos[self.agent_yaw_adr] = yaw
        if data.sensordata[self.grounded_sensor] > 0.0:
            if move:
                data.qvel[self.agent_velocity.start] += move * AGENT_DV_PER_FRAME * math.cos(yaw)
                data.qvel[self.agent_velocity.start + 1] += move * AGENT_DV_PER_FRAME * math.sin(yaw)
            else:
                data.qvel[self.agent_velocity] *= QUICK_STOP_RATIO
        mujoco.mj_step(self.model, data, nstep=FRAME_SUBSTEPS)


def _add_agent(world_body, agent: Placed):
    x, y, z = agent.position
    body = world_body.add_body(name="agent", pos=[x, z, y + AGENT_RADIUS])
    # Slide joints with Unity's drag as damping (all three axes: PhysX damps the whole linear velocity)
    # and a hinge the env sets directly: rotation is frozen, turning is instant.
    for axis, jname in (([1, 0, 0], "agent_x"), ([0, 1, 0], "agent_y"), ([0, 0, 1], "agent_z")):
        body.add_joint(name=jname, type=mujoco.mjtJoint.mjJNT_SLIDE, axis=axis, damping=AGENT_DAMPING)
    body.add_joint(name="agent_yaw", type=mujoco.mjtJoint.mjJNT_HINGE, axis=[0, 0, 1])
    # Frictionless contact (condim 1, priority over everything): the agent glides, and drag and the
    # no-move action's quick stop do all the braking, as in TrainingAgent (our reading: its collider
    # has no physic material, and ARENAS.md's speeds leave floor friction out).
    body.add_geom(name="agent_ball", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[AGENT_RADIUS, 0, 0],
                  mass=AGENT_MASS, rgba=[0.25, 0.35, 0.8, 1], condim=1, priority=1, group=AGENT_GEOM_GROUP)
    # TrainingAgent is grounded while a contact's normal points up (OnCollisionStay: normal.y > 0);
    # a touch sensor on this site (the ball's lower cap) says the same without Python per contact.
    body.add_site(name="agent_foot", type=mujoco.mjtGeom.mjGEOM_SPHERE, size=[AGENT_RADIUS, 0, 0],
                  pos=[0, 0, -GROUNDED_SITE_OFFSET], group=HIDDEN_GEOM_GROUP)
    body.add_camera(name="eye", pos=[EYE_FORWARD, 0, EYE_HEIGHT], quat=_EYE_QUAT, fovy=FOVY)
    return body


def _add_grounded_sensor(spec):
    spec.add_sensor(name="agent_grounded", type=mujoco.mjtSensor.mjSENS_TOUCH, objtype=mujoco.mjtObj.mjOBJ_SITE,
                    objname="agent_foot")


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
    vis.map.znear = NEAR_CLIP / ARENA_SIZE  # clip planes are in units of the model extent (40)
    # Unity's far clip (70) is past everything in a 40 x 40 arena (diagonal 57); MuJoCo has one far
    # plane for all cameras and the overhead one, 60 up, needs more (at 80 it loses the floor).
    vis.map.zfar = OVERHEAD_FAR_CLIP / ARENA_SIZE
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
    _add_grounded_sensor(spec)

    goals_spec, zones, bounce_specs = [], [], []
    for n, obj in enumerate(objects):
        name = f"{obj.type}_{n}"
        row = CATALOGUE[obj.type]
        row.build(wb, spec, obj, name)
        if row.is_goal:
            size = goal_diameter(obj)
            multi = row.kind == "multi"
            goals_spec.append((name, obj.type, size / 2, -size if row.kind == "bad" else size, not multi, multi))
            if row.bounces:
                bounce_specs.append((name, bounce_velocity(obj)))
        elif row.is_zone:
            pos = mujoco_pos(obj)
            zones.append(Zone(obj.type, row.kind, (pos[0], pos[1]), (obj.size[0] / 2, obj.size[2] / 2),
                              math.radians(-obj.rotation)))

    model = spec.compile()
    overlaps = int(overlapping_geom_pairs([agent, *objects]).sum())
    if overlaps:  # objects inside one another: room for their contacts beside MuJoCo's own estimate
        spec.memory = model.narena + overlap_memory(overlaps)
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
        agent_yaw_adr=int(model.jnt_qposadr[jid[3]]),
        agent_velocity=slice(int(model.jnt_dofadr[jid[0]]), int(model.jnt_dofadr[jid[2]]) + 1),
        grounded_sensor=int(model.sensor_adr[model.sensor("agent_grounded").id]),
        eye_camera=model.camera("eye").id,
        overhead_camera=model.camera("overhead").id,
    )


def initial_yaw(agent: Placed) -> float:
    """MuJoCo yaw (counter-clockwise from +x) of an Animal-AI rotation (clockwise from +z)."""
    return math.radians(90.0 - agent.rotation)
