"""The Animal-AI object catalogue: canonical names, old aliases, size ranges.

One row per object type. The builder for each type lives in ``builders.py``
and is looked up by the canonical name; adding a type means adding a row here
and a builder there.
"""

from __future__ import annotations

from dataclasses import dataclass


@dataclass(frozen=True)
class ObjectType:
    name: str
    size_min: tuple[float, float, float]  # Animal-AI (x, y, z): width, height, depth
    size_max: tuple[float, float, float]
    movable: bool = False
    kind: str = "solid"  # solid | goal | zone | agent
    fixed_size: tuple[float, float, float] | None = None  # ignores `sizes`

    def clamp_size(self, size: tuple[float, float, float]) -> tuple[float, float, float]:
        """Animal-AI clamps sizes to the type's range instead of rejecting them."""
        if self.fixed_size is not None:
            return self.fixed_size
        return tuple(min(max(s, lo), hi) for s, lo, hi in zip(size, self.size_min, self.size_max))


_WALL = ((0.1, 0.1, 0.1), (40.0, 10.0, 40.0))
_TUNNEL = ((2.5, 2.5, 2.5), (10.0, 10.0, 10.0))
_BLOCK = ((0.5, 0.5, 0.5), (10.0, 10.0, 10.0))
_SHAPED = ((1.0, 0.3, 3.0), (5.0, 2.0, 20.0))
_GOAL = ((0.5, 0.5, 0.5), (5.0, 5.0, 5.0))
_ZONE = ((1.0, 0.0, 1.0), (40.0, 0.0, 40.0))

CATALOGUE: dict[str, ObjectType] = {
    t.name: t
    for t in [
        ObjectType("Agent", (1, 1, 1), (1, 1, 1), movable=True, kind="agent", fixed_size=(1.0, 1.0, 1.0)),
        ObjectType("Wall", *_WALL),
        ObjectType("WallTransparent", *_WALL),
        ObjectType("Ramp", (0.5, 0.1, 0.5), (40.0, 10.0, 40.0)),
        ObjectType("CylinderTunnel", *_TUNNEL),
        ObjectType("CylinderTunnelTransparent", *_TUNNEL),
        ObjectType("LightBlock", *_BLOCK, movable=True),
        ObjectType("HeavyBlock", *_BLOCK, movable=True),
        ObjectType("UBlock", *_SHAPED, movable=True),
        ObjectType("LBlock", *_SHAPED, movable=True),
        ObjectType("JBlock", *_SHAPED, movable=True),
        ObjectType("HollowBox", (0.5, 0.5, 0.5), (5.0, 5.0, 5.0), movable=True),
        ObjectType("GoodGoal", *_GOAL, kind="goal"),
        ObjectType("GoodGoalBounce", *_GOAL, movable=True, kind="goal"),
        ObjectType("GoodGoalMulti", *_GOAL, kind="goal"),
        ObjectType("GoodGoalMultiBounce", *_GOAL, movable=True, kind="goal"),
        ObjectType("BadGoal", *_GOAL, kind="goal"),
        ObjectType("BadGoalBounce", *_GOAL, movable=True, kind="goal"),
        ObjectType("DeathZone", *_ZONE, kind="zone"),
        ObjectType("HotZone", *_ZONE, kind="zone"),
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
