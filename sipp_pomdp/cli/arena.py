"""`sipp-pomdp arena check|show|run`: validate, look at, and smoke-run arena files."""

from __future__ import annotations

import argparse
import sys
import time
import warnings

import imageio.v3 as iio
import numpy as np

from sipp_pomdp.arena.config import ArenaFileError, load_arena_config
from sipp_pomdp.arena.env import ArenaEnv
from sipp_pomdp.arena.files import arena_files, resolve_arena
from sipp_pomdp.arena.world import MAX_RENDER_SIZE
from sipp_pomdp.files import UsageError, check_output_path


def add_arguments(parser: argparse.ArgumentParser) -> None:
    sub = parser.add_subparsers(dest="arena_command", metavar="ACTION", required=True)
    check = sub.add_parser("check", help="validate arena files or folders of them; prints a table")
    check.add_argument("paths", nargs="+", help="arena files (.yaml) or folders")
    check.add_argument("--lenient", action="store_true", help="skip unknown object types with a warning")

    show = sub.add_parser("show", help="render the overhead and first-person views side by side")
    show.add_argument("path", help="an arena file or a task name (goal, goal_tunnel, ...)")
    show.add_argument("--out", default="view.png", help="PNG to write (default view.png)")
    show.add_argument("--seed", type=int, default=0)
    show.add_argument("--arena-index", type=int, default=None, help="which arena of the file (default: as reset draws)")
    show.add_argument("--size", type=int, default=384, help="pixels per view (default 384)")
    show.add_argument("--quality", choices=("fast", "high"), default="high")
    show.add_argument("--lenient", action="store_true")

    run = sub.add_parser("run", help="load, build and run random-action steps of every arena in files/folders")
    run.add_argument("paths", nargs="+")
    run.add_argument("--steps", type=int, default=50, help="random-action steps per arena (default 50)")
    run.add_argument("--seed", type=int, default=0)
    run.add_argument("--lenient", action="store_true")


def check(paths: list[str], lenient: bool = False) -> int:
    """Validate arena files; print a table; 1 if any failed (or none was found)."""
    files = arena_files(paths)
    rows, failures, total_arenas, total_items, types = [], [], 0, 0, set()
    for f in files:
        try:
            with warnings.catch_warnings(record=True) as caught:
                warnings.simplefilter("always")
                config = load_arena_config(f, lenient=lenient)
        except ArenaFileError as exc:
            failures.append((f, str(exc)))
            rows.append((str(f), "-", "-", "FAIL"))
            continue
        n_items = sum(len(a.items) for a in config.arenas)
        names = sorted({i.name for a in config.arenas for i in a.items})
        total_arenas += len(config.arenas)
        total_items += n_items
        types.update(names)
        status = "ok" + (f" ({len(caught)} warning{'s' * (len(caught) > 1)})" if caught else "")
        rows.append((str(f), str(len(config.arenas)), str(n_items), status))
        for w in caught:
            print(f"warning: {w.message}", file=sys.stderr)
    width = max([len(r[0]) for r in rows] + [4])
    print(f"{'file':<{width}}  arenas  items  status")
    for r in rows:
        print(f"{r[0]:<{width}}  {r[1]:>6}  {r[2]:>5}  {r[3]}")
    print(f"\n{len(files)} files, {total_arenas} arenas, {total_items} items, "
          f"{len(types)} object types: {', '.join(sorted(types))}")
    print(f"{len(files) - len(failures)} passed, {len(failures)} failed")
    for f, reason in failures:
        print(f"FAIL {reason}")
    return 1 if failures or not files else 0


def show(path: str, out: str, seed: int = 0, arena_index: int | None = None, size: int = 384,
         quality: str = "high", lenient: bool = False) -> int:
    """Write a PNG of the overhead and first-person views of one arena."""
    if not 8 <= size <= MAX_RENDER_SIZE:
        raise UsageError(f"--size {size}: expected 8 to {MAX_RENDER_SIZE} pixels")
    out = check_output_path(out, "--out")
    config = load_arena_config(resolve_arena(path), lenient=lenient)
    if arena_index is not None and not 0 <= arena_index < len(config.arenas):
        raise UsageError(f"--arena-index {arena_index}: {config.path} has {len(config.arenas)} arenas "
                         f"(0 to {len(config.arenas) - 1})")
    env = ArenaEnv(config, quality=quality, arena_index=arena_index)
    try:
        _, info = env.reset(seed=seed)
        image = np.concatenate([env.render_overhead(size), env.render_first_person(size)], axis=1)
    finally:
        env.close()
    iio.imwrite(out, image)
    print(f"wrote {out} (arena {info['arena_index']}: overhead left, first-person right)")
    return 0


def smoke_run(paths: list[str], steps: int = 50, seed: int = 0, lenient: bool = False) -> int:
    """Build every arena of the files and take random-action steps in it; 1 if any failed."""
    files = arena_files(paths)
    passed, failures = 0, []
    start = time.perf_counter()
    for f in files:
        try:
            with warnings.catch_warnings():
                warnings.simplefilter("ignore")
                config = load_arena_config(f, lenient=lenient)
            env = ArenaEnv(config)
            rng = np.random.default_rng(seed)
            for index in range(len(config.arenas)):
                obs, _ = env.reset(seed=seed, options={"arena_index": index})
                for _ in range(steps):
                    obs, _, terminated, truncated, _ = env.step(int(rng.integers(9)))
                    if terminated or truncated:
                        obs, _ = env.reset(options={"arena_index": index})
                if obs.shape != (84, 84, 3):
                    raise RuntimeError(f"observation has shape {obs.shape}")
            env.close()
            passed += 1
            print(f"ok   {f} ({len(config.arenas)} arenas x {steps} steps)")
        except Exception as exc:  # noqa: BLE001 - every failure is reported with its reason
            failures.append((f, f"{type(exc).__name__}: {exc}"))
            print(f"FAIL {f}: {type(exc).__name__}: {exc}")
    print(f"\n{passed} passed, {len(failures)} failed ({time.perf_counter() - start:.1f} s)")
    return 1 if failures or not files else 0


def run(args: argparse.Namespace) -> int:
    if args.arena_command == "check":
        return check(args.paths, args.lenient)
    if args.arena_command == "show":
        return show(args.path, args.out, args.seed, args.arena_index, args.size, args.quality, args.lenient)
    return smoke_run(args.paths, args.steps, args.seed, args.lenient)
