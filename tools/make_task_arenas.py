"""Write the five SIPP task files in arenas/ (run once; the YAML files are the data).

The SIPP paper (section 5.4.1): in Goal "the agent and goal can be anywhere in
the arena", in Goal behind wall "the agent and goal positions are different in
each configuration"; the tunnel and wall tasks keep their layout. Positions
are drawn at every reset with Animal-AI's own randomness (-1 in a component is
drawn uniformly, sipp_pomdp/arena/layout.py), so the reset seed fixes the
episode:
- goal: one arena, agent and goal anywhere (the goal never overlaps the agent);
- goal_behind_wall: the layout turned four ways; the agent on one of two lines
  on the near side, the goal on one of two lines behind the wall, each at a
  random place along its line, with a random heading;
- goal_tunnel, goal_occluded_tunnel, goal_on_wall: the layout fixed; the agent
  anywhere along one of eight lines clear of the objects (3 and 6 units in
  from each side of the arena), with a random heading.
``randomizeArenas: true`` makes the reset seed draw the arena too.
Usage: python tools/make_task_arenas.py
"""

from __future__ import annotations

import math
from pathlib import Path

OUT = Path(__file__).resolve().parents[1] / "arenas"
TIME_LIMIT = 1000
GREY = (153, 153, 153)
R = -1  # Animal-AI: a component of -1 is drawn at random

# Agent starts clear of the fixed layouts: lines 3 and 6 in from each side, random along them.
EDGE_LINES = [(R, 0, v) for v in (3, 6, 34, 37)] + [(v, 0, R) for v in (3, 6, 34, 37)]

# Each task: items as (name, (x, y, z), rotation, (sx, sy, sz), colour or None); agent starts as
# (position, rotation); "quarters": how many ways the whole arena is turned about the centre.
TASKS = {
    "goal": dict(
        about="Reach the goal; no obstacles. Agent and goal are anywhere; the goal may start behind the agent.",
        variants=[[("GoodGoal", (R, 0, R), 0, (1, 1, 1), None)]],
        starts=[((R, 0, R), R)],
        quarters=1,
    ),
    "goal_behind_wall": dict(
        about="Find a goal hidden behind a wall: the agent must go around it.",
        variants=[[("Wall", (20, 0, 20), 0, (24, 3, 1), GREY), ("GoodGoal", (R, 0, z), 0, (1, 1, 1), None)]
                  for z in (30, 36)],
        starts=[((R, 0, z), R) for z in (4, 10)],
        quarters=4,
    ),
    "goal_tunnel": dict(
        about="The goal lies inside a transparent tunnel open at both ends; the tunnel walls are solid.",
        variants=[[
            ("CylinderTunnelTransparent", (20, 0, 20), 0, (8, 5, 10), (200, 220, 255)),
            ("GoodGoal", (20, 0, 20), 0, (1, 1, 1), None),
        ]],
        starts=[(p, R) for p in EDGE_LINES],
        quarters=1,
    ),
    "goal_occluded_tunnel": dict(
        about="The same tunnel, both entrances blocked by movable boxes the agent must push aside.",
        variants=[[
            ("CylinderTunnelTransparent", (20, 0, 20), 0, (8, 5, 10), (200, 220, 255)),
            ("GoodGoal", (20, 0, 20), 0, (1, 1, 1), None),
            ("LightBlock", (20, 0, 14.0), 0, (9, 2, 1), None),
            ("LightBlock", (20, 0, 26.0), 0, (9, 2, 1), None),
        ]],
        starts=[(p, R) for p in EDGE_LINES],
        quarters=1,
    ),
    "goal_on_wall": dict(
        about="The goal is on top of an L-shaped wall; find the ramp, climb it, stay on the wall.",
        variants=[[
            ("Wall", (20, 0, 22), 0, (4, 2, 16), (60, 60, 220)),
            ("Wall", (27, 0, 28), 0, (10, 2, 4), (60, 60, 220)),
            ("Ramp", (20, 0, 11), 180, (4, 2, 6), (230, 40, 230)),
            ("GoodGoal", (30, 2, 28), 0, (1, 1, 1), None),
        ]],
        starts=[(p, R) for p in EDGE_LINES],
        quarters=1,
    ),
}


def turn(pos, rotation, quarter):
    """Turn a position and rotation by `quarter` x 90 degrees clockwise about the centre.

    A random component stays random: it moves to the other axis on an odd quarter.
    """
    r = math.radians(90 * quarter)
    dx, dz = (0 if pos[0] == R else pos[0] - 20), (0 if pos[2] == R else pos[2] - 20)
    x = 20 + dx * math.cos(r) + dz * math.sin(r)
    z = 20 - dx * math.sin(r) + dz * math.cos(r)
    random_x, random_z = pos[0] == R, pos[2] == R
    if quarter % 2:
        random_x, random_z = random_z, random_x
    x, z = (R if random_x else round(x, 3)), (R if random_z else round(z, 3))
    return (x, pos[1], z), (R if rotation == R else (rotation + 90 * quarter) % 360)


def fmt(v):
    return f"{v:g}"


def item_yaml(name, pos, rotation, size, colour):
    lines = [
        "    - !Item",
        f"      name: {name}",
        f"      positions: [!Vector3 {{x: {fmt(pos[0])}, y: {fmt(pos[1])}, z: {fmt(pos[2])}}}]",
        f"      rotations: [{fmt(rotation)}]",
    ]
    if size is not None:
        lines.append(f"      sizes: [!Vector3 {{x: {fmt(size[0])}, y: {fmt(size[1])}, z: {fmt(size[2])}}}]")
    if colour is not None:
        lines.append(f"      colors: [!RGB {{r: {colour[0]}, g: {colour[1]}, b: {colour[2]}}}]")
    return "\n".join(lines)


def task_yaml(task, spec):
    n = spec["quarters"] * len(spec["variants"]) * len(spec["starts"])
    out = [
        f"# {task}: {spec['about']}",
        f"# {n} arena(s); -1 is drawn at random at every reset, so the reset seed fixes the episode.",
        "# Generated by tools/make_task_arenas.py; binary reward: 1 for reaching the goal.",
        "!ArenaConfig",
        f"randomizeArenas: {'true' if n > 1 else 'false'}",
        "arenas:",
    ]
    index = 0
    for quarter in range(spec["quarters"]):
        for items in spec["variants"]:
            for start_pos, start_rot in spec["starts"]:
                out.append(f"  {index}: !Arena")
                out.append(f"    t: {TIME_LIMIT}")
                out.append("    pass_mark: 0")
                out.append("    items:")
                pos, rot = turn(start_pos, start_rot, quarter)
                out.append(item_yaml("Agent", pos, rot, None, None))
                for name, p, r, size, colour in items:
                    p2, r2 = turn(p, r, quarter)
                    out.append(item_yaml(name, p2, r2, size, colour))
                index += 1
    return "\n".join(out) + "\n"


if __name__ == "__main__":
    for task, spec in TASKS.items():
        (OUT / f"{task}.yaml").write_text(task_yaml(task, spec))
        print("wrote", OUT / f"{task}.yaml")
