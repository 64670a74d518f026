"""What goal_on_wall asks of an agent, measured on the env (issue 50).

1. Scripted path lengths: ``task_route`` + ``WaypointController`` from the start drawn at each
   of ``--seeds`` resets: agent steps to the ramp's foot (the agent's centre first over the
   ramp's footprint, x 18..22, z >= 8), onto the wall top (y > 1.9) and to the goal, and how
   many starts need the detour around the wall (start z > 7).
2. Falling off: the agent is driven by the scripted route to a point on the L's long arm
   (x 18..22, z 14..30, 2 high), stopped, set on the arm's axis (x 20, z 15) and given a
   heading offset from the axis (+z); then it holds forward (also capped speeds, forward +
   a turn, and the L's corner taken without stopping). It falls when its centre leaves the
   ramp and wall top and it then lands on the floor (y < 0.3). Also from rest at the ramp's
   foot (a run-up: it arrives on the wall at speed). Last, the agent's own speed and turn
   per step (on the floor along z = 3, shifted back 30 units whenever it nears the east
   wall, its velocity kept).

Nothing here changes the task: only the agent's pose at a trial's start is set.

    source .venv/bin/activate && MUJOCO_GL=egl \
        nice -n 10 taskset -c 1 python benchmarks/goal_on_wall_reach.py [--seeds 50]

Prints markdown tables.
"""

from __future__ import annotations

import argparse
import math
import statistics

import mujoco

from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.scripted import (FORWARD, LEFT, NOOP, RIGHT, STEP_SECONDS, WaypointController,
                                       bearing, heading_error, task_route)
from sipp_pomdp.envs import resolve_arena

TASK = "goal_on_wall"
ARM_X, ARM_Z = (18.0, 22.0), (14.0, 30.0)  # the long arm's top; the short arm: x 22..32, z 26..30
RAMP_Z = (8.0, 14.0)
GOAL = (30.0, 28.0)


# ---------------------------------------------------------------- helpers

def speed(env) -> float:
    v = env.agent_velocity
    return math.hypot(v[0], v[2])


def place(env, x=None, z=None, rotation=None, still=True):
    """Set the agent's arena x, z (same height) and rotation (degrees clockwise from +z)."""
    q, data = env.world.agent_qpos, env.data
    p = env.agent_position
    if x is not None:
        data.qpos[q[0]] += x - p[0]  # MuJoCo x = arena x
    if z is not None:
        data.qpos[q[1]] += z - p[2]  # MuJoCo y = arena z
    if rotation is not None:
        data.qpos[q[3]] = math.radians(90.0 - rotation)
    if still:
        data.qvel[env.world.agent_velocity] = 0.0
    mujoco.mj_forward(env.world.model, data)


def drive_to_and_stop(env, point, seed=0):
    """Reset, follow the scripted route up to ``point`` (x, z), braking there, and stop."""
    env.reset(seed=seed)
    route = task_route(TASK, env)
    cut = route.index((20.0, 5.0)) + 1  # the ramp's foot waypoint; then up the axis to point
    route = route[:cut] + ([(20.0, 10.0)] if point[1] > 10 else []) + [point, (point[0], point[1] + 1)]
    ctl = WaypointController(route)
    for _ in range(600):
        if ctl.index >= len(route) - 1:
            break
        env.step(ctl.act(env))
    for _ in range(40):
        if speed(env) < 0.05:
            break
        env.step(NOOP)
    return env.agent_position.copy()


def on_top(x, z) -> bool:
    """Over the ramp or the L's top (the agent's centre)."""
    return (ARM_X[0] <= x <= ARM_X[1] and RAMP_Z[0] <= z <= ARM_Z[1]) or (22.0 <= x <= 32.0 and 26.0 <= z <= 30.0)


def edge(p, prev) -> str:
    """Which edge the agent's centre crossed going from prev to p."""
    x, z = p[0], p[2]
    if z < RAMP_Z[0]:
        return "back off the ramp's foot"
    if z < ARM_Z[0]:
        return "ramp's " + ("west" if x < 20 else "east") + " side"
    if x < ARM_X[0]:
        return "arm's west side"
    if z > ARM_Z[1]:
        return "north end"
    if x > 32.0:
        return "short arm's east end"
    return "short arm's south side" if prev[2] >= 26.0 else "arm's east side"


def hold(env, action, steps=120, then=None):
    """Hold ``action`` (or ``then(env, k)``'s choice) until the agent leaves the top and lands on
    the floor, reaches the goal, or ``steps`` pass. Returns the step, path and speed where its
    centre first left the ramp and wall top (after it was over them), and the highest y."""
    prev = env.agent_position.copy()
    path, was_on, left, peak = 0.0, on_top(prev[0], prev[2]), None, prev[1]
    for k in range(1, steps + 1):
        _, _, terminated, truncated, info = env.step(then(env, k) if then else action)
        p = env.agent_position.copy()
        path += math.hypot(p[0] - prev[0], p[2] - prev[2])
        peak = max(peak, p[1])
        inside = on_top(p[0], p[2])
        if left is None and was_on and not inside and p[1] > 0.3:
            left = dict(steps=k, path=path, speed=speed(env), where=edge(p, prev))
        was_on = was_on or inside
        prev = p
        if info["success"]:
            return dict(goal=True, fell=False, steps=k, path=path, peak=peak)
        if left and p[1] < 0.3:
            return dict(left, goal=False, fell=True, peak=peak)
        if terminated or truncated:
            break
    return dict(goal=False, fell=False, steps=k, path=path, peak=peak,
                where="stayed on" if was_on else "never got on")


def mean_speed(r) -> float:
    """Mean speed (u/s) up to where the agent left the top, or the end."""
    return r["path"] / (r["steps"] * STEP_SECONDS)


def describe(r) -> str:
    if r["goal"]:
        return f"reached the goal ({r['steps']} steps)"
    if not r["fell"]:
        return f"{r['where']} ({r['steps']} steps)"
    air = f", airborne to y {r['peak']:.1f}" if r["peak"] > 2.3 else ""
    return f"{r['steps']} steps, {r['path']:.1f} u, {r['speed']:.0f} u/s, {r['where']}{air}"


def capped(cap, turn_at=None):
    """Forward while under ``cap`` u/s (else no move, which brakes); from z >= turn_at on, steer
    at the goal without stopping (forward or no move as the cap says, plus a turn while more than
    4 degrees off its bearing: 12 degrees a step)."""
    state = {"homing": False}

    def act(env, k):
        move = FORWARD if speed(env) < cap else NOOP
        p = env.agent_position
        if turn_at is not None and p[2] >= turn_at:
            state["homing"] = True
        if state["homing"]:
            err = heading_error(env.agent_rotation, bearing((p[0], p[2]), GOAL))
            if abs(err) > 4.0:
                return move + (RIGHT if err > 0 else LEFT)
        return move
    return act


def fmt_stats(xs):
    return f"{min(xs)} / {statistics.median(xs):g} / {max(xs)}" if xs else "-"


# ---------------------------------------------------------------- 1. path lengths

def path_lengths(env, seeds):
    rows = []
    for seed in range(seeds):
        env.reset(seed=seed)
        start = env.agent_position.copy()
        route = task_route(TASK, env)
        detour = start[2] > 7
        ctl = WaypointController(route)
        foot = top = goal = None
        for _ in range(1000):
            _, _, terminated, truncated, info = env.step(ctl.act(env))
            x, y, z = env.agent_position
            k = info["steps"]
            if foot is None and ARM_X[0] <= x <= ARM_X[1] and z >= RAMP_Z[0]:
                foot = k
            if top is None and y > 1.9:
                top = k
            if info["success"]:
                goal = k
            if terminated or truncated:
                break
        rows.append(dict(seed=seed, detour=detour, foot=foot, top=top, goal=goal))
    print(f"### 1. Scripted route (task_route + WaypointController), {seeds} reset seeds\n")
    print("| starts | n | to the ramp's foot | onto the wall top (y > 1.9) | to the goal | wall top to goal | failed |")
    print("|---|---|---|---|---|---|---|")
    for name, sel in (("all", rows), ("no detour (start z <= 7)", [r for r in rows if not r["detour"]]),
                      ("detour around the wall", [r for r in rows if r["detour"]])):
        cols = [fmt_stats([r[c] for r in sel if r[c] is not None]) for c in ("foot", "top", "goal")]
        cols.append(fmt_stats([r["goal"] - r["top"] for r in sel if r["goal"] and r["top"]]))
        print(f"| {name} | {len(sel)} | " + " | ".join(cols) + f" | {sum(r['goal'] is None for r in sel)} |")
    print("\nagent steps, min / median / max; 1 agent step = 6 physics frames = 0.12 s; episodes last 1000\n")


# ---------------------------------------------------------------- 2. falling off

def start_on(env, z0, rotation):
    """Driven by the route to the arm's axis near z0 (or the ramp's foot), stopped, set at (20, z0)."""
    stop = drive_to_and_stop(env, (20.0, 15.0) if z0 > 10 else (20.0, 5.0))
    place(env, x=20.0, z=z0, rotation=rotation % 360)
    return stop


FULL = math.inf
CAPS = (5.0, 10.0, 20.0, FULL)


def cap_name(cap):
    return "full" if cap == FULL else f"{cap:g} u/s"


def falls(env):
    stop = start_on(env, 15.0, 0.0)
    offsets = (0, 5, 10, 15, 20, 30, 45)
    print("### 2a. Straight ahead at full forward, heading offset from the long arm's axis\n")
    print(f"Stopped by the route at x {stop[0]:.2f}, z {stop[2]:.2f}, then set at x 20, z 15 at rest "
          "(1 unit past the ramp's top; 15 units of arm ahead, 2 to either side), or at rest at the "
          "ramp's foot (x 20, z 6: 2 units of floor, the 6-unit ramp, then the top at speed). West: "
          "toward x = 18 (open all along); east: toward x = 22 (open for z < 26, then the short arm). "
          "Each cell: steps and path until the agent's centre leaves the top, its speed there, the "
          "edge (every one of these then landed on the floor).\n")
    print("| offset (deg) | from rest on top, west | from rest on top, east | run-up from the ramp's foot, west |")
    print("|---|---|---|---|")
    for off in offsets:
        cells = []
        for z0, sign in ((15.0, -1), (15.0, 1), (6.0, -1)):
            start_on(env, z0, sign * off)
            cells.append(describe(hold(env, FORWARD)))
        print(f"| {off} | " + " | ".join(cells) + " |")

    print("\n### 2b. The same at capped speeds (west, from rest on top): steps until it leaves the top\n")
    print("Forward while under the cap, else no move (brakes x0.9 a frame): the speed swings between "
          "about half the cap and the cap (one forward step adds up to ~6 u/s, one no-move halves it). "
          "Each cell: steps until its centre leaves the top, its mean speed till then, the edge.\n")
    print("| offset (deg) | " + " | ".join(cap_name(c) for c in CAPS) + " |")
    print("|---|" + "---|" * len(CAPS))
    for off in offsets:
        cells = []
        for cap in CAPS:
            start_on(env, 15.0, -off)
            r = hold(env, None, steps=400, then=capped(cap))
            cells.append(f"{r['steps']} (mean {mean_speed(r):.0f} u/s, {r['where']})" if r["fell"] else describe(r))
        print(f"| {off} | " + " | ".join(cells) + " |")

    print("\n### 2c. Turning on the wall top\n")
    print("| from rest at x 20, z 15, heading +z | result |")
    print("|---|---|")
    for name, act in (("forward + right held", FORWARD + RIGHT), ("forward + left held", FORWARD + LEFT)):
        start_on(env, 15.0, 0.0)
        print(f"| {name} | {describe(hold(env, act))} |")
    # The L's corner, without stopping: forward (capped) along the arm's axis; from z_turn on,
    # steer at the goal (forward + turn). Which z_turn reach the goal, at each cap.
    print("\nThe L's corner without stopping: forward (capped as in 2b) along the axis from rest at "
          "z 15; from z_turn on, steer at the goal (30, 28) with forward + turn (no in-place turns).\n")
    print("| cap | mean speed (u/s) | reaches the goal from z_turn = (steps) | leaves the top from z_turn = |")
    print("|---|---|---|---|")
    for cap in (5.0, 10.0, 15.0, 20.0, 30.0, FULL):
        made, failed, speeds = [], [], []
        for z_turn in (16, 18, 20, 22, 24, 26, 28):
            start_on(env, 15.0, 0.0)
            r = hold(env, None, steps=400, then=capped(cap, turn_at=z_turn))
            speeds.append(mean_speed(r))
            (made.append(f"{z_turn} ({r['steps']})") if r["goal"] else failed.append(f"{z_turn} ({r['where']})"))
        print(f"| {cap_name(cap)} | {min(speeds):.0f}-{max(speeds):.0f} | {', '.join(made) or 'none'} | "
              f"{', '.join(failed) or 'none'} |")

    print("\n### 2d. Our agent's speed and turn per agent step (on the floor, from rest, forward held)\n")
    env.reset(seed=0)
    for _ in range(3):  # let the agent settle on the floor (it starts 0.01 above it, not grounded)
        env.step(NOOP)
    place(env, x=4.0, z=3.0, rotation=90.0)
    print("| forward steps from rest | speed (u/s) | units this step |")
    print("|---|---|---|")
    prev_x, shifted = env.agent_position[0], 0.0
    for k in range(1, 41):
        env.step(FORWARD)
        x = env.agent_position[0] + shifted
        last_step = x - prev_x
        if k in (1, 2, 3, 4, 5, 6, 8, 10, 15, 20, 30, 40):
            print(f"| {k} | {speed(env):.1f} | {last_step:.2f} |")
        prev_x = x
        if env.agent_position[0] > 34:  # back 30 units, velocity kept
            place(env, x=env.agent_position[0] - 30.0, still=False)
            shifted += 30.0
    top = speed(env)
    x0 = env.agent_position[0] + shifted
    n = 0
    while speed(env) > 0.05 and n < 50:
        env.step(NOOP)
        n += 1
        if env.agent_position[0] > 34:
            place(env, x=env.agent_position[0] - 30.0, still=False)
            shifted += 30.0
    coast = env.agent_position[0] + shifted - x0
    rot0 = env.agent_rotation
    env.step(RIGHT)
    turn = (env.agent_rotation - rot0) % 360
    print(f"\nAfter 40 forward steps: {top:.1f} u/s, {last_step:.2f} u per agent step "
          f"(terminal: 1.2 u/s a frame x 0.976 / 0.024 = 48.8 u/s); "
          f"no-move from there: stops in {n} steps, {coast:.1f} u. "
          f"Turn: {turn:.1f} deg per agent step (2 deg a frame x 6 frames), 90 deg in "
          f"{math.ceil(90 / turn)} steps.\n")


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--seeds", type=int, default=50)
    args = parser.parse_args()
    env = ArenaEnv(resolve_arena(TASK))
    path_lengths(env, args.seeds)
    falls(env)
    env.close()


if __name__ == "__main__":
    main()
