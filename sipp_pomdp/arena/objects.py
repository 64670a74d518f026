"""The two records the arena modules pass around: a type's catalogue row and a placed copy.

``ObjectType`` is what a type means (catalogue.py holds the rows); ``Placed`` is one object copy
with every value decided (layout.py draws them, world.py builds them, builders.py takes one at a
time). They sit below every other arena module, so that the modules import in one direction:
objects -> builders -> catalogue -> geometry -> config -> layout -> world -> env.
"""

from __future__ import annotations

from dataclasses import dataclass
from typing import Callable

# What touching an object does (env.py): "good" ends the episode a success, "multi" is a
# success once all are eaten, "bad" ends it, "death_zone" ends it, "hot_zone" costs a little
# each frame; "solid" and "agent" do nothing.
KINDS = ("solid", "agent", "good", "multi", "bad", "death_zone", "hot_zone")
GOAL_KINDS = ("good", "multi", "bad")
ZONE_KINDS = ("death_zone", "hot_zone")


@dataclass(frozen=True)
class ObjectType:
    name: str
    size_min: tuple[float, float, float]  # Animal-AI (x, y, z): width, height, depth
    size_max: tuple[float, float, float]
    builder: Callable[..., object] | None  # builders.build_*(world, spec, obj, row, name); None: the agent (world.py)
    kind: str = "solid"  # one of KINDS
    bounces: bool = False  # a free, elastic goal launched along its facing direction
    rgba: tuple[float, float, float, float] | None = None  # None: the item's own colour, with `alpha`
    alpha: float = 1.0
    mass: float | None = None  # a movable block's mass, whatever its size, spread over its boxes by volume
    density: float | None = None  # a bouncing goal's density
    geoms: int = 1  # MuJoCo geoms the builder makes (layout.py budgets them; a test pins it)
    fixed_size: tuple[float, float, float] | None = None  # ignores `sizes`

    def __post_init__(self):
        assert self.kind in KINDS, self.kind

    @property
    def is_goal(self) -> bool:
        """A sphere the agent eats by touching it."""
        return self.kind in GOAL_KINDS

    @property
    def moves(self) -> bool:
        """A body with joints (the agent, a movable block, a bouncing goal): it collides with
        everything, where two fixed bodies never collide with each other."""
        return self.kind == "agent" or self.mass is not None or self.bounces

    @property
    def is_zone(self) -> bool:
        """A floor marking that never collides."""
        return self.kind in ZONE_KINDS

    def build(self, world, spec, obj, name: str):
        """Add one placed object of this type to the spec's world body."""
        return self.builder(world, spec, obj, self, name)

    def clamp_size(self, size: tuple[float, float, float]) -> tuple[float, float, float]:
        """Animal-AI clamps sizes to the type's range instead of rejecting them."""
        if self.fixed_size is not None:
            return self.fixed_size
        return tuple(min(max(s, lo), hi) for s, lo, hi in zip(size, self.size_min, self.size_max))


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
