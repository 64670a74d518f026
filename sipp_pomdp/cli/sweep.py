"""`sipp-pomdp sweep`: the arguments -> a grid of cells, run by run.sweep locally or on Ray."""

from __future__ import annotations

import argparse
import signal
import sys
import time

from sipp_pomdp.run.sweep import (ELSEWHERE, Display, GridError, Stop, duration, find_grid, load_grid, plan,
                                  raise_stop, run_local, run_ray, shipped_grids, write_reports)


def add_arguments(parser: argparse.ArgumentParser) -> None:
    parser.description = (
        "Train every cell of a grid file (tasks x agents x seeds x set values), each an ordinary train run "
        "directory in the grid's output folder; re-running the command skips finished runs and resumes the "
        "others. With --backend ray the output folder must be on a path every node can reach (a shared "
        "filesystem mounted at the same path): each worker checks it and fails with a clear message if not. "
        "A grid file holds tasks (or arenas: arena files, or atari: games), agents, seeds (a list or a count), "
        "set (KEY: value or KEY: [values], a product), budget (live steps: a number or one per task), num_envs "
        "and out; see sweeps/paper_arenas.yaml.")
    parser.add_argument("grid", metavar="GRID",
                        help=f"a grid file, or a shipped grid (sweeps/*.yaml): {', '.join(shipped_grids())}")
    parser.add_argument("--out", help="output folder (default: the grid's `out`)")
    parser.add_argument("--steps", type=int, help="one live-step budget for every run, e.g. a short try of a grid "
                        "(give it its own --out)")
    parser.add_argument("--backend", choices=("local", "ray"), default="local",
                        help="local: a pool of processes on this machine (default); ray: a Ray cluster")
    parser.add_argument("--address", help="Ray cluster address (a cluster belongs on a private network only: "
                        "see docs/sweeps.md) (default: RAY_ADDRESS, else a Ray of the sweep's own on this machine, "
                        "listening on 127.0.0.1 only)")
    parser.add_argument("--cores-per-run", type=int, default=1, metavar="N",
                        help="CPU cores per run (default 1): local runs are pinned to their own N cores, with torch "
                             "threads and env workers to match; with Ray, the CPUs each task asks for")
    parser.add_argument("--gpus-per-run", type=float, default=0, metavar="G",
                        help="GPUs per run, trained with --device cuda: 0.5 puts two runs on a card, 2 gives a run "
                             "two cards (default 0: CPU)")
    parser.add_argument("--retries", type=int, default=3, metavar="N",
                        help="Ray: times a run whose worker died is retried, resuming from its checkpoint (default 3)")
    parser.add_argument("--refresh", type=float, default=5.0, metavar="S",
                        help="seconds between refreshes of the progress table (default 5)")
    parser.add_argument("--dry-run", action="store_true", help="check the grid and list its runs; start nothing")
    parser.add_argument("--no-report", action="store_true", help="no report at the end")


def run(args: argparse.Namespace) -> int:
    try:
        if args.steps is not None and args.steps < 1:
            raise GridError(f"--steps must be positive, got {args.steps}")
        if args.gpus_per_run < 0:
            raise GridError(f"--gpus-per-run must be >= 0, got {args.gpus_per_run}")
        if args.backend == "local" and args.address:
            raise GridError("--address is for --backend ray")
        cells = load_grid(find_grid(args.grid), args.out, args.steps)
        states = plan(cells)
        out = cells[0].run_dir.parent
        if args.dry_run:
            for cell in cells:
                print(f"{states[cell.name]:<7} {cell.run_dir}  ({cell.config['total_steps']:,} live steps)")
            return 0
        try:
            out.mkdir(parents=True, exist_ok=True)
        except OSError as exc:
            raise GridError(f"cannot make the output folder {out}: {exc.strerror}") from None
        display = Display(cells, states, args.refresh)
        previous = signal.signal(signal.SIGTERM, raise_stop)
        started = time.monotonic()
        try:
            if args.backend == "local":
                run_local(cells, states, display, args.cores_per_run, args.gpus_per_run)
            else:
                run_ray(cells, states, display, out, args.address, args.cores_per_run, args.gpus_per_run,
                        args.retries)
        except (Stop, KeyboardInterrupt):
            display.draw(force=True)
            print("sipp-pomdp sweep: stopped; run the same command again to resume", file=sys.stderr)
            return 130
        finally:
            signal.signal(signal.SIGTERM, previous)
        display.final()
        elsewhere = [c for c in cells if states[c.name].startswith(ELSEWHERE)]
        failed = [c for c in cells if states[c.name] != "done" and c not in elsewhere]
        done = len(cells) - len(failed) - len(elsewhere)
        print(f"sipp-pomdp sweep: {done}/{len(cells)} runs finished in "
              f"{duration(time.monotonic() - started)} ({out})")
        if not args.no_report:
            for path in write_reports(cells, out):
                print(f"wrote {path}")
        if elsewhere:
            print(f"sipp-pomdp sweep: {len(elsewhere)} run(s) skipped, {ELSEWHERE}: "
                  f"{', '.join(f'{c.name} ({states[c.name][len(ELSEWHERE) + 2:-1]})' for c in elsewhere)}; "
                  "run the same command again once they have finished", file=sys.stderr)
        if failed:
            print(f"sipp-pomdp sweep: {len(failed)} run(s) failed: {', '.join(c.name for c in failed)} "
                  f"(logs in {out / 'logs'}); run the same command again to retry them", file=sys.stderr)
        return 1 if failed or elsewhere else 0
    except GridError as exc:
        print(f"sipp-pomdp sweep: error: {exc}", file=sys.stderr)
        return 2
