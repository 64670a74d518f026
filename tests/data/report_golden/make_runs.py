"""Wrote tests/data/report_golden/runs once (hand-made run directories, fixed numbers):
`python tests/data/report_golden/make_runs.py tests/data/report_golden/runs` into an empty folder."""
import csv, sys
from pathlib import Path
import numpy as np
import yaml

ROOT = Path(sys.argv[1])
REPLAY = {'enabled': True, 'buffer_size': 10, 'prob': 0.3, 'draw': 'episode', 'ties': 'newest',
          'threshold': 0.0, 'logp': 'current'}
COMMIT = {"starts": [{"commit": "0123456789abcdef0123456789abcdef01234567", "dirty": False}]}
REPLAY_COLS = ["replay_fraction", "buffer_size", "replays_completed", "replay_reward_per_episode",
               "buffer_mean_length", "buffer_mean_age"]


def run(folder, name, kind, env, agent, seed, rows, total, replay=None, commits=None, replay_cols=False):
    d = ROOT / folder / name
    d.mkdir(parents=True)
    config = {"env": {"kind": kind, "name": env}, "agent": {"name": agent}, "seed": seed,
              "total_steps": total, "num_envs": 8}
    if replay is not None:
        config["agent"]["replay"] = replay
    (d / "config.yaml").write_text(yaml.safe_dump(config, sort_keys=False))
    if commits is not None:
        (d / "provenance.yaml").write_text(yaml.safe_dump(commits, sort_keys=False))
    cols = ["live_steps", "episodes", "new_episodes", "success_rate", "episode_return", "sps", "policy_loss"]
    if replay_cols:
        cols += REPLAY_COLS
    with open(d / "metrics.csv", "w", newline="") as f:
        w = csv.writer(f, lineterminator="\n")
        w.writerow(cols)
        for r in rows:
            w.writerow([r.get(c, "") for c in cols])


def arena_rows(rng, steps, plateau, replay_cols=False):
    rows, total = [], 0
    for i, s in enumerate(steps):
        n = int(rng.integers(0, 4))
        total += n
        frac = (i + 1) / len(steps)
        v = "" if n == 0 else round(min(1.0, max(0.0, plateau * frac + rng.normal(0, 0.05))), 3)
        r = {"live_steps": s, "episodes": total, "new_episodes": n, "success_rate": v,
             "episode_return": v, "sps": round(float(rng.uniform(400, 600)), 1), "policy_loss": round(float(rng.normal(0, 0.01)), 4)}
        if replay_cols:
            size = min(10, i)
            done = int(rng.integers(0, 3)) if size else 0
            r.update(replay_fraction=round(0.05 * size / 2, 3), buffer_size=size, replays_completed=done,
                     replay_reward_per_episode="" if not done else round(float(rng.choice([0.5, 1.0])), 2),
                     buffer_mean_length="" if not size else 100 + 10 * i, buffer_mean_age="" if not size else 50 * i)
        rows.append(r)
    return rows


rng = np.random.default_rng(26)
steps = [1000 * (i + 1) for i in range(12)]
for seed, plateau in enumerate([0.45, 0.75, 0.3]):
    run("arena", f"goal-ppo-seed{seed}", "arena", "goal", "ppo", seed, arena_rows(rng, steps, plateau), 12000,
        commits=COMMIT if seed < 2 else None)
for seed, plateau in enumerate([0.8, 0.6, 0.7]):
    replay = REPLAY if seed < 2 else {k: v for k, v in {**REPLAY, "draw": "segment"}.items() if k != "ties"}
    st = steps if seed != 1 else steps[:9]  # a shorter run
    run("arena", f"goal-sipp_replay-seed{seed}", "arena", "goal", "sipp_replay", seed,
        arena_rows(rng, st, plateau, replay_cols=True), 12000, replay=replay, commits=COMMIT, replay_cols=True)
tsteps = [2000 * (i + 1) for i in range(8)]
for agent, plateaus in (("ppo", [0.1, 0.4]), ("sil_ppo", [0.4, 0.35])):
    for seed, plateau in enumerate(plateaus):
        run("arena", f"goal_tunnel-{agent}-seed{seed}", "arena", "goal_tunnel.yaml", agent, seed,
            arena_rows(rng, tsteps, plateau), 16000)
# a run that has not finished an episode yet: skipped with a note
run("arena", "goal_tunnel-ppo-seed2", "arena", "goal_tunnel", "ppo", 2,
    [{"live_steps": 500, "episodes": 0, "new_episodes": 0, "sps": 480.0, "policy_loss": 0.0}], 16000)


def atari_rows(rng, steps, final):
    rows, total = [], 0
    for i, s in enumerate(steps):
        n = int(rng.integers(0, 3))
        total += n
        v = "" if n == 0 else round(final * (i + 1) / len(steps) + float(rng.normal(0, 20)), 1)
        rows.append({"live_steps": s, "episodes": total, "new_episodes": n, "episode_return": v,
                     "sps": round(float(rng.uniform(200, 300)), 1), "policy_loss": 0.0})
    return rows


asteps = [25_000 * (i + 1) for i in range(10)]
for agent, finals in (("atari_rnd", [600.0, 900.0]), ("atari_rnd_sipp", [1100.0, 800.0])):
    for seed, final in enumerate(finals):
        run("atari", f"Gravitar-{agent}-seed{seed}", "atari", "ALE/Gravitar-v5" if seed else "Gravitar", agent,
            seed, atari_rows(rng, asteps, final), 250_000)
run("atari", "Venture-atari_rnd-seed0", "atari", "Venture", "atari_rnd", 0, atari_rows(rng, asteps, 50.0), 250_000)
