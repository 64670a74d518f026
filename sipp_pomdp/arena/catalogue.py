"""The Animal-AI object catalogue: one row per object type, and the old aliases.

A row owns what its type means, in the manner of dm_control composer's
entities: its size range, its builder (in ``builders.py``), its kind (what
touching it does: ``env.py`` applies the rules by kind), its mass or density,
and its colour. Adding a type is one row here and one builder there; nothing
else reads an object's name to learn what it is.
"""

from __future__ import annotations

from sipp_pomdp.arena import builders
from sipp_pomdp.arena.look import GOAL_SCREEN_RGB, TRANSPARENT_ALPHA, unlit_rgba
from sipp_pomdp.arena.objects import ObjectType

_WALL = ((0.1, 0.1, 0.1), (40.0, 10.0, 40.0))
_TUNNEL = ((2.5, 2.5, 2.5), (10.0, 10.0, 10.0))
_BLOCK = ((0.5, 0.5, 0.5), (10.0, 10.0, 10.0))
_SHAPED = ((1.0, 0.3, 3.0), (5.0, 2.0, 20.0))
_GOAL = ((0.5, 0.5, 0.5), (5.0, 5.0, 5.0))
_ZONE = ((1.0, 0.0, 1.0), (40.0, 0.0, 40.0))
_GOOD, _MULTI, _BAD = (unlit_rgba(GOAL_SCREEN_RGB[n]) for n in ("GoodGoal", "GoodGoalMulti", "BadGoal"))
_BOUNCE_DENSITY = 0.5
# Colours: goals unlit at Animal-AI's on-screen colours (look.py), zones and the two crates fixed
# and lit, every other type the item's own colour.

# Movable blocks weigh what their Animal-AI prefab's Rigidbody says, whatever their size
# (Kinds-of-Intelligence-CFI/animal-ai-unity, Assets/Prefabs/Moveable/<type>.prefab, m_Mass;
# LightBlock.prefab: m_Mass 220, m_Drag 0).
CATALOGUE: dict[str, ObjectType] = {
    t.name: t
    for t in [
        ObjectType("Agent", (1, 1, 1), (1, 1, 1), None, kind="agent", fixed_size=(1.0, 1.0, 1.0)),
        ObjectType("Wall", *_WALL, builders.build_wall),
        ObjectType("WallTransparent", *_WALL, builders.build_wall, alpha=TRANSPARENT_ALPHA),
        ObjectType("Ramp", (0.5, 0.1, 0.5), (40.0, 10.0, 40.0), builders.build_ramp),
        ObjectType("CylinderTunnel", *_TUNNEL, builders.build_tunnel, geoms=16),
        ObjectType("CylinderTunnelTransparent", *_TUNNEL, builders.build_tunnel, alpha=TRANSPARENT_ALPHA, geoms=16),
        ObjectType("LightBlock", *_BLOCK, builders.build_block, rgba=(0.72, 0.55, 0.35, 1.0), mass=220.0),
        ObjectType("HeavyBlock", *_BLOCK, builders.build_block, rgba=(0.45, 0.33, 0.2, 1.0), mass=420.0),
        ObjectType("UBlock", *_SHAPED, builders.build_u_block, mass=180.0, geoms=3),
        ObjectType("LBlock", *_SHAPED, builders.build_l_block, mass=180.0, geoms=2),
        ObjectType("JBlock", *_SHAPED, builders.build_j_block, mass=180.0, geoms=2),
        ObjectType("HollowBox", (0.5, 0.5, 0.5), (5.0, 5.0, 5.0), builders.build_hollow_box, mass=500.0, geoms=4),
        ObjectType("GoodGoal", *_GOAL, builders.build_goal, kind="good", rgba=_GOOD),
        ObjectType("GoodGoalBounce", *_GOAL, builders.build_goal, kind="good", bounces=True, rgba=_GOOD,
                   density=_BOUNCE_DENSITY),
        ObjectType("GoodGoalMulti", *_GOAL, builders.build_goal, kind="multi", rgba=_MULTI),
        ObjectType("GoodGoalMultiBounce", *_GOAL, builders.build_goal, kind="multi", bounces=True, rgba=_MULTI,
                   density=_BOUNCE_DENSITY),
        ObjectType("BadGoal", *_GOAL, builders.build_goal, kind="bad", rgba=_BAD),
        ObjectType("BadGoalBounce", *_GOAL, builders.build_goal, kind="bad", bounces=True, rgba=_BAD,
                   density=_BOUNCE_DENSITY),
        ObjectType("DeathZone", *_ZONE, builders.build_zone, kind="death_zone", rgba=(0.85, 0.05, 0.05, 1.0)),
        ObjectType("HotZone", *_ZONE, builders.build_zone, kind="hot_zone", rgba=(1.0, 0.55, 0.1, 1.0)),
    ]
}

# Older Animal-AI files use these names for the same objects.
ALIASES: dict[str, str] = {
    "Cardbox1": "LightBlock",
    "Cardbox2": "HeavyBlock",
    "UObject": "UBlock",
    "LObject": "LBlock",
    "LObject2": "JBlock",
    "JObject": "JBlock",
}


def canonical_name(name: str) -> str | None:
    """The catalogue name for ``name`` (old or new spelling), or None if unknown."""
    name = ALIASES.get(name, name)
    return name if name in CATALOGUE else None


def supported_names() -> list[str]:
    return sorted(CATALOGUE) + sorted(ALIASES)
