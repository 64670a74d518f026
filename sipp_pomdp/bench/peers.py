"""`sipp-pomdp bench peers`: agent steps/s beside Memory Maze and Miniworld, in one run.

Every system is stepped with uniformly random actions, at each ``--sizes``
(square frames; 64 is Memory Maze's native size), in one process and as a
Gymnasium ``AsyncVectorEnv`` of each ``--vector`` size (one process per copy,
started by forkserver, the same for every system). Each measurement runs in a
fresh Python process whose environment variables are set before anything is
imported, so the systems' OpenGL setups never meet. Measurements alternate
round by round over all systems (the order within a group rotates each round),
so machine drift hits all alike; the best of the rounds is reported. For our
tasks in one process the raw MuJoCo limit of the same model (see
``sipp_pomdp.bench.env``) is measured right beside each round.

The peers are the packages of the ``bench`` extra and nothing here installs
them: Memory Maze 9x9 (``memory-maze``, which imports the old ``gym``; run
through its dm_env interface, as ``MemoryMaze-9x9-v0`` builds it), and
Miniworld's ``MiniWorld-Maze-v0`` and ``MiniWorld-FourRooms-v0``
(``miniworld``; headless pyglet on EGL). A system whose packages are missing is
skipped with the install line. Peers run with the environment you give them;
``--lp-num-threads`` sets llvmpipe's thread count for every system alike.
"""

from __future__ import annotations

import importlib.util
import json
import os
import statistics
import subprocess
import sys
import time
from dataclasses import dataclass
from functools import partial

import gymnasium  # already loaded: importing sipp_pomdp registers the ids
import numpy as np

from sipp_pomdp.bench.results import write_rows
from sipp_pomdp.registration import TASK_IDS

OURS = tuple(TASK_IDS)
INSTALL_LINE = "pip install 'sipp-pomdp[bench]'"
RESULT_MARKER = "SIPP_PEERS_RESULT "


@dataclass(frozen=True)
class Peer:
    label: str  # what the table calls it
    modules: tuple[str, ...]  # import names that must be present
    packages: str  # the pip names of those modules
    env_defaults: dict  # environment variables its process needs, unless already set


PEERS = {
    "memory_maze_9x9": Peer("MemoryMaze-9x9", ("memory_maze", "gym"), "memory-maze gym", {"MUJOCO_GL": "egl"}),
    "miniworld_maze": Peer("MiniWorld-Maze", ("miniworld", "pyglet"), "miniworld", {"PYOPENGL_PLATFORM": "egl"}),
    "miniworld_fourrooms": Peer("MiniWorld-FourRooms", ("miniworld", "pyglet"), "miniworld",
                                {"PYOPENGL_PLATFORM": "egl"}),
}
MINIWORLD_IDS = {"miniworld_maze": "MiniWorld-Maze-v0", "miniworld_fourrooms": "MiniWorld-FourRooms-v0"}
ALIASES = {"ours": OURS, "peers": tuple(PEERS), "all": OURS + tuple(PEERS)}


# --------------------------------------------------------------------- systems


def resolve_systems(names: list[str]) -> list[str]:
    """Expand groups, keep order, drop repeats; a clear error for an unknown name."""
    out: list[str] = []
    for name in names:
        expanded = ALIASES.get(name, (name,))
        for system in expanded:
            if system not in OURS and system not in PEERS:
                raise ValueError(f"unknown system {name!r}; choose from {', '.join(OURS + tuple(PEERS))} "
                                 f"or {', '.join(ALIASES)}")
            if system not in out:
                out.append(system)
    return out


def missing_packages(system: str) -> list[str]:
    """Import names of a peer's packages that are not installed (ours need nothing extra)."""
    if system not in PEERS:
        return []
    return [m for m in PEERS[system].modules if importlib.util.find_spec(m) is None]


def skip_message(system: str, missing: list[str]) -> str:
    return (f"{label(system)}: skipped, {', '.join(missing)} not installed; "
            f"install the bench extra: {INSTALL_LINE} (or: pip install {PEERS[system].packages})")


def label(system: str) -> str:
    return PEERS[system].label if system in PEERS else system


def system_environ(system: str, lp_num_threads: str | None, base: dict | None = None) -> dict:
    """The environment a measurement process of ``system`` starts with."""
    env = dict(os.environ if base is None else base)
    if system in PEERS:
        for key, value in PEERS[system].env_defaults.items():
            env.setdefault(key, value)
    if lp_num_threads is not None:
        env["LP_NUM_THREADS"] = str(lp_num_threads)
    return env


class MemoryMazeEnv(gymnasium.Env):
    """Memory Maze through its dm_env interface as a Gymnasium env (what ``MemoryMaze-9x9-v0`` builds).

    The dm_control task is built at the first reset, in the process that steps
    it, so ``AsyncVectorEnv``'s throwaway copy in the parent costs nothing.
    """

    metadata = {"render_modes": []}

    def __init__(self, size: int):
        self.size = size
        self.observation_space = gymnasium.spaces.Box(0, 255, (size, size, 3), dtype=np.uint8)
        self.action_space = gymnasium.spaces.Discrete(6)
        self._env = None

    def reset(self, *, seed=None, options=None):
        super().reset(seed=seed)
        if self._env is None:
            from memory_maze import tasks  # here: optional, and only in its own measurement process

            self._env = tasks.memory_maze_9x9(image_only_obs=True, camera_resolution=self.size, seed=seed)
        return self._env.reset().observation, {}

    def step(self, action):
        ts = self._env.step(int(action))
        terminated = ts.last() and ts.discount == 0.0
        return ts.observation, float(ts.reward), terminated, ts.last() and not terminated, {}

    def close(self):
        if self._env is not None:
            self._env.close()
            self._env = None


def make_system_env(system: str, size: int):
    """One Gymnasium env of ``system`` with ``size`` x ``size`` RGB frames."""
    if system in OURS:
        from sipp_pomdp.envs import make_env  # here: a peer's process must not load our MuJoCo/GL stack

        return make_env(system, size=size)
    if system == "memory_maze_9x9":
        return MemoryMazeEnv(size)
    if system in MINIWORLD_IDS:
        import pyglet  # here: optional, and only in its own measurement process

        pyglet.options["headless"] = True  # before miniworld imports pyglet.gl
        import miniworld  # noqa: F401 - registers the MiniWorld ids; here: optional, after pyglet's option

        return gymnasium.make(MINIWORLD_IDS[system], obs_width=size, obs_height=size)
    raise ValueError(f"unknown system {system!r}")


def _stacked_system_env(system: str, size: int, frame_stack: int):
    env = make_system_env(system, size)
    if frame_stack > 1:
        env = gymnasium.wrappers.FrameStackObservation(env, frame_stack, padding_type="reset")
    return env


def make_system_vector_env(system: str, size: int, num_envs: int, frame_stack: int):
    """``num_envs`` copies, each in its own process; ours through ``make_vector_env`` (the same construction)."""
    if system in OURS:
        from sipp_pomdp.envs import make_vector_env  # here: a peer's process must not load our MuJoCo/GL stack

        return make_vector_env(system, num_envs, frame_stack=frame_stack, vectorization="async", size=size)
    fns = [partial(_stacked_system_env, system, size, frame_stack) for _ in range(num_envs)]
    return gymnasium.vector.AsyncVectorEnv(fns, context="forkserver")


# ----------------------------------------------------------------- measurement

def _single_rate(env, steps: int, rng) -> float:
    actions = rng.integers(0, env.action_space.n, size=steps)
    start = time.perf_counter()
    for a in actions:
        _, _, terminated, truncated, _ = env.step(int(a))
        if terminated or truncated:
            env.reset()
    return steps / (time.perf_counter() - start)


def _vector_rate(venv, steps: int, rng) -> float:
    n = venv.num_envs
    vsteps = max(steps // n, 1)
    actions = rng.integers(0, venv.single_action_space.n, size=(vsteps, n))
    start = time.perf_counter()
    for a in actions:
        venv.step(a)
    return vsteps * n / (time.perf_counter() - start)


def measure(system: str, size: int, envs: int, steps: int, frame_stack: int = 1) -> dict:
    """One measurement, in this process: {"rate": agent steps/s} (+ "raw" for ours in one process)."""
    rng = np.random.default_rng(0)
    if envs == 1:
        env = make_system_env(system, size)
        env.reset(seed=0)
        _single_rate(env, min(50, steps), rng)  # warm up: first frames, JIT'd shaders, caches
        if system in OURS:
            from sipp_pomdp.bench.env import env_rate, raw_rate  # here: it loads MuJoCo, as above

            # ours: the env and the raw MuJoCo loop play the same actions from the same start
            actions = rng.integers(0, 9, size=steps)
            env.reset(seed=1)
            start_state = (env.unwrapped.data.qpos.copy(), env.unwrapped.data.qvel.copy())
            result = {"rate": env_rate(env, actions),
                      "raw": raw_rate(env.unwrapped, actions, start_state)}
        else:
            result = {"rate": _single_rate(env, steps, rng)}
        env.close()
        return result
    venv = make_system_vector_env(system, size, envs, frame_stack)
    try:
        venv.reset(seed=0)
        _vector_rate(venv, 20 * envs, rng)  # warm up the workers
        return {"rate": _vector_rate(venv, steps, rng)}
    finally:
        venv.close()


def _measure_main(spec_json: str) -> int:
    """Entry point of a measurement process: prints one result line."""
    spec = json.loads(spec_json)
    result = measure(spec["system"], spec["size"], spec["envs"], spec["steps"], spec["frame_stack"])
    print(RESULT_MARKER + json.dumps(result), flush=True)
    return 0


class MeasurementError(RuntimeError):
    pass


def run_measurement(system: str, size: int, envs: int, steps: int, frame_stack: int,
                    lp_num_threads: str | None, timeout: float) -> dict:
    """Run :func:`measure` in a fresh process with the system's environment; its result dict."""
    spec = json.dumps({"system": system, "size": size, "envs": envs, "steps": steps, "frame_stack": frame_stack})
    code = "import sys; from sipp_pomdp.bench.peers import _measure_main; sys.exit(_measure_main(sys.argv[1]))"
    try:
        proc = subprocess.run([sys.executable, "-c", code, spec], env=system_environ(system, lp_num_threads),
                              capture_output=True, text=True, timeout=timeout)
    except subprocess.TimeoutExpired as exc:
        raise MeasurementError(f"took longer than --timeout {timeout:g} s") from exc
    for line in reversed(proc.stdout.splitlines()):
        if line.startswith(RESULT_MARKER):
            return json.loads(line[len(RESULT_MARKER):])
    tail = "\n".join((proc.stderr or proc.stdout).strip().splitlines()[-15:])
    raise MeasurementError(f"exit status {proc.returncode}:\n{tail}")


# -------------------------------------------------------------------- schedule

@dataclass(frozen=True)
class Cell:
    round: int
    size: int
    envs: int
    system: str


def schedule(systems: list[str], sizes: list[int], env_counts: list[int], rounds: int) -> list[Cell]:
    """Every (size, envs, system) once per round; within a (size, envs) group the
    system order rotates by one each round, so no system always goes first."""
    cells = []
    for r in range(rounds):
        shift = r % len(systems) if systems else 0
        order = systems[shift:] + systems[:shift]
        for size in sizes:
            for envs in env_counts:
                cells.extend(Cell(r, size, envs, s) for s in order)
    return cells


# ----------------------------------------------------------------------- table

def summarize(results: dict, systems: list[str], sizes: list[int], env_counts: list[int]) -> list[dict]:
    """Rows of the table from ``results[(system, size, envs)] = [{"rate":..., "raw":...}, ...]``.

    A row's figure is the best round; ``ours_over_<peer>`` is that row's best
    over the peer's best in the same size and process count (our rows only).
    """
    peers = [s for s in systems if s in PEERS]
    rows = []
    for size in sizes:
        for envs in env_counts:
            best = {s: max(r["rate"] for r in results[(s, size, envs)])
                    for s in systems if results.get((s, size, envs))}
            for system in systems:
                runs = results.get((system, size, envs))
                if not runs:
                    continue
                rates = [r["rate"] for r in runs]
                raws = [r["raw"] for r in runs if "raw" in r]
                row = {"system": label(system), "kind": "ours" if system in OURS else "peer", "size": size,
                       "envs": envs, "steps_per_s": round(max(rates), 1),
                       "median_steps_per_s": round(statistics.median(rates), 1), "rounds": len(rates),
                       "raw_mujoco_per_s": round(max(raws), 1) if raws else "",
                       "ours_over_raw": round(max(rates) / max(raws), 3) if raws else ""}
                single = results.get((system, size, 1))
                row["scaling_over_1"] = (round(max(rates) / max(r["rate"] for r in single), 2)
                                         if single and envs != 1 else "")
                for peer in peers:
                    ok = system in OURS and peer in best
                    row[f"ours_over_{label(peer)}"] = round(best[system] / best[peer], 2) if ok else ""
                rows.append(row)
    return rows


def format_table(rows: list[dict]) -> str:
    """The rows as text, one block per (size, envs)."""
    if not rows:
        return "(nothing measured)"
    ratio_cols = [k for k in rows[0] if k.startswith("ours_over_") and k != "ours_over_raw"]
    header = (f"{'system':<22} {'steps/s':>8} {'median':>8} {'raw MuJoCo':>10} {'/raw':>5} {'x 1 proc':>8}"
              + "".join(f" {'/' + c[len('ours_over_'):]:>20}" for c in ratio_cols))
    lines = []
    group = None
    for row in rows:
        if (row["size"], row["envs"]) != group:
            group = (row["size"], row["envs"])
            procs = "1 process" if row["envs"] == 1 else f"AsyncVectorEnv of {row['envs']}"
            lines += ["", f"{row['size']}x{row['size']}, {procs}", header]

        def cell(value, width, fmt):
            return f"{value:>{width}{fmt}}" if value != "" else " " * width

        lines.append(f"{row['system']:<22} {row['steps_per_s']:>8.0f} {row['median_steps_per_s']:>8.0f} "
                     f"{cell(row['raw_mujoco_per_s'], 10, '.0f')} {cell(row['ours_over_raw'], 5, '.2f')} "
                     f"{cell(row['scaling_over_1'], 8, '.2f')}"
                     + "".join(" " + cell(row[c], 20, '.2f') for c in ratio_cols))
    return "\n".join(lines[1:])


# ------------------------------------------------------------------------- run

def check_options(steps: int, rounds: int, sizes, vector, frame_stack: int) -> None:
    """A ValueError naming the option that is out of range."""
    if steps < 1 or rounds < 1:
        raise ValueError("--steps and --rounds must be >= 1")
    if not sizes or any(s < 8 for s in sizes):
        raise ValueError("--sizes must be one or more sizes >= 8")
    if any(n < 2 for n in vector):
        raise ValueError("--vector sizes must be >= 2 (one process is always measured)")
    if frame_stack < 1:
        raise ValueError("--frame-stack must be >= 1")


def run(systems=("all",), steps=1000, rounds=3, sizes=(84, 64), vector=(2, 4), frame_stack=1, lp_num_threads=None,
        timeout=900.0, csv_path=None) -> int:
    """The peers benchmark; the table also to the CSV file ``csv_path``."""
    try:
        check_options(steps, rounds, sizes, vector, frame_stack)
        systems = resolve_systems(systems)
    except ValueError as exc:
        print(f"error: {exc}", file=sys.stderr)
        return 2
    available = []
    for system in systems:
        missing = missing_packages(system)
        if missing:
            print(skip_message(system, missing))
        else:
            available.append(system)
    if not available:
        print("error: nothing to measure", file=sys.stderr)
        return 2

    sizes = list(dict.fromkeys(sizes))
    env_counts = [1] + [n for n in dict.fromkeys(vector) if n != 1]
    cells = schedule(available, sizes, env_counts, rounds)
    if lp_num_threads is not None:
        lp = f"{lp_num_threads} (--lp-num-threads, every system)"
    elif "LP_NUM_THREADS" in os.environ:
        lp = f"{os.environ['LP_NUM_THREADS']} (from the environment, every system)"
    else:
        lp = "ours 0 (its default), peers unset (llvmpipe's default)"
    print(f"peers benchmark: {len(available)} systems, sizes {sizes}, processes {env_counts}, "
          f"{steps} random-action steps x {rounds} rounds = {len(cells)} measurements; "
          f"LP_NUM_THREADS: {lp}; {os.cpu_count()} CPUs", flush=True)

    results: dict = {}
    failed: dict[str, str] = {}
    start = time.perf_counter()
    for i, cell in enumerate(cells, 1):
        if cell.system in failed:
            continue
        prefix = (f"[{i}/{len(cells)} round {cell.round + 1} {time.perf_counter() - start:5.0f}s] "
                  f"{cell.size}px x{cell.envs} {label(cell.system):<22}")
        try:
            result = run_measurement(cell.system, cell.size, cell.envs, steps, frame_stack,
                                     lp_num_threads, timeout)
        except MeasurementError as exc:
            failed[cell.system] = str(exc)
            print(f"{prefix} FAILED ({exc}); skipping {label(cell.system)} from here on", flush=True)
            continue
        results.setdefault((cell.system, cell.size, cell.envs), []).append(result)
        raw = f"  (raw MuJoCo {result['raw']:.0f})" if "raw" in result else ""
        print(f"{prefix} {result['rate']:8.0f} steps/s{raw}", flush=True)

    rows = summarize(results, available, sizes, env_counts)
    print("\nagent steps/s with random actions (best of rounds); /PEER = ours over that peer, same size "
          "and process count; /raw = ours over the raw MuJoCo loop; x 1 proc = over one process\n")
    print(format_table(rows))
    if csv_path and rows:
        write_rows(rows, csv_path)
        print(f"\nwrote {csv_path}")
    for system, why in failed.items():
        print(f"\n{label(system)} failed: {why}", file=sys.stderr)
    return 1 if failed or not rows else 0
