"""``--atari``: per game, the RND and RND+SIPP final scores beside the figures quoted from the
paper (atari.md, atari.csv), and one learning-curve plot per game with frames on the x-axis."""

from __future__ import annotations

from pathlib import Path

from sipp_pomdp.run.report.plots import plot_curves
from sipp_pomdp.run.report.runs import ReportError, group_runs, load_runs
from sipp_pomdp.run.report.stats import Summary, summarize
from sipp_pomdp.run.report.tables import (csv_num, csv_text, fmt, format_steps, markdown_table, runs_table_csv,
                                          write_texts)

# Quoted from the paper (Chaudhary, Behera, Mondal, "Match or Replay", appendix:
# RND vs RND+SIPP on hard-exploration Atari, about 2 billion frames per run).
# Not measured here.
PAPER_ATARI_SCORES = {  # keyed by the names of sipp_pomdp.atari.SIPP_GAMES
    "Gravitar": {"RND": 3906, "RND+SIPP": 4363},
    "Venture": {"RND": 1859, "RND+SIPP": 1813},
    "Solaris": {"RND": 3282, "RND+SIPP": 3589},
}
PAPER_ATARI_FRAMES = 2_000_000_000
ATARI_FRAME_SKIP = 4
# Preset stem -> the paper's name for the agent.
ATARI_AGENT_LABELS = {"atari_rnd": "RND", "atari_rnd_sipp": "RND+SIPP"}


def atari_label(agent: str) -> str:
    return ATARI_AGENT_LABELS.get(agent, agent)


def atari_table_markdown(summaries: list[Summary], final_fraction: float) -> str:
    rows = []
    for s in summaries:
        label = atari_label(s.agent)
        paper = PAPER_ATARI_SCORES.get(s.task, {}).get(label)
        rows.append([s.task, label, len(s.finals), fmt(s.mean, 1), fmt(s.std, 1),
                     ", ".join(format_steps(x * ATARI_FRAME_SKIP) for x in s.last_steps),
                     "–" if paper is None else paper,
                     "–" if paper is None else "~" + format_steps(PAPER_ATARI_FRAMES)])
    return markdown_table(
        ["game", "agent", "seeds", "score mean", "std", "frames used per run", "paper score (quoted)",
         "paper frames (quoted)"], rows,
        ["Scores: raw game score of full episodes; final = episode-weighted mean over each run's last "
         f"{final_fraction:.0%} of live steps; std = sample standard deviation across seeds (ddof=1). "
         f"Frames = live steps x {ATARI_FRAME_SKIP} (frame-skip).",
         "The paper columns are **quoted from the paper** (Chaudhary, Behera, Mondal, \"Match or Replay\", "
         "appendix: RND vs RND+SIPP, about 2 billion frames per run); they were not measured here."])


def atari_table_csv(summaries: list[Summary], final_fraction: float) -> str:
    header = [
        "game", "agent", "preset", "seeds", "score_mean", "score_std", "frames_min", "frames_max",
        "frames_per_run", "paper_score_quoted", "paper_frames_quoted", "final_fraction",
    ]
    rows = []
    for s in summaries:
        label = atari_label(s.agent)
        paper = PAPER_ATARI_SCORES.get(s.task, {}).get(label)
        frames = [x * ATARI_FRAME_SKIP for x in s.last_steps]
        rows.append([
            s.task, label, s.agent, len(s.finals), repr(s.mean), csv_num(s.std), min(frames), max(frames),
            ";".join(str(f) for f in frames), "" if paper is None else paper,
            "" if paper is None else PAPER_ATARI_FRAMES, final_fraction,
        ])
    return csv_text(header, rows)


def make_atari_report(run_dirs: list[str | Path], out: str | Path, smooth_window: int = 1,
                      grid_points: int = 200, final_fraction: float = 0.1) -> list[Path]:
    """atari.md / atari.csv beside the paper's figures, and atari_<Game>.png/.svg per game."""
    out = Path(out)
    runs = load_runs(run_dirs)
    not_atari = [r.path for r in runs if r.env_kind != "atari"]
    if not_atari:
        raise ReportError(f"--atari takes Atari runs only; these are arena runs: {', '.join(map(str, not_atari))}")
    # RND before RND+SIPP, as in the paper's table.
    groups = group_runs(runs)
    order = {a: i for i, a in enumerate(ATARI_AGENT_LABELS)}
    groups = dict(sorted(groups.items(), key=lambda kv: (kv[0][0], order.get(kv[0][1], len(order)), kv[0][1])))
    summaries = [summarize(task, agent, members, final_fraction) for (task, agent), members in groups.items()]
    written = []
    for game in dict.fromkeys(task for task, _ in groups):
        game_groups = {k: v for k, v in groups.items() if k[0] == game}
        written += plot_curves(game_groups, out / f"atari_{game}", smooth_window, grid_points,
                               x_scale=ATARI_FRAME_SKIP, x_label="frames", labels=ATARI_AGENT_LABELS)
    return written + write_texts(out, [
        ("atari.md", atari_table_markdown(summaries, final_fraction)),
        ("atari.csv", atari_table_csv(summaries, final_fraction)),
        ("runs.csv", runs_table_csv(groups, final_fraction, out)),
    ])
