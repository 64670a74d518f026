"""metrics.csv across versions: a run whose metrics.csv predates a column still resumes; rows are
cut back by iteration, since rollouts that only replay add no live steps."""

import csv

import pytest

from sipp_pomdp.run.rundir import BASE_COLUMNS, RunDirError, truncate_metrics


def test_an_older_metrics_file_gains_the_new_columns_and_keeps_its_rows(tmp_path):
    path = tmp_path / "metrics.csv"
    old = [c for c in BASE_COLUMNS if c not in ("replay_fraction", "wall_time")]  # as if written before them
    rows = [{c: str(i * 10 + k) for k, c in enumerate(old)} for i in range(3)]
    rows[0]["live_steps"], rows[1]["live_steps"], rows[2]["live_steps"] = "100", "200", "300"
    for i, row in enumerate(rows):
        row["iteration"] = str(i + 1)
    with open(path, "w", newline="") as f:
        writer = csv.DictWriter(f, fieldnames=old)
        writer.writeheader()
        writer.writerows(rows)
        f.write("400,1,2\n")  # a row cut short by a kill
    truncate_metrics(path, BASE_COLUMNS, iteration=2)  # the checkpoint was at iteration 2 (200 live steps)
    with open(path, newline="") as f:
        kept = list(csv.DictReader(f))
    assert list(kept[0]) == BASE_COLUMNS
    assert [r["live_steps"] for r in kept] == ["100", "200"]
    assert all(r[c] == rows[i][c] for i, r in enumerate(kept) for c in old)
    assert all(r["replay_fraction"] == "" and r["wall_time"] == "" for r in kept)


def test_a_metrics_file_of_another_kind_is_refused(tmp_path):
    path = tmp_path / "metrics.csv"
    path.write_text("step,reward\n1,0\n")
    with pytest.raises(RunDirError, match="has columns"):
        truncate_metrics(path, BASE_COLUMNS, iteration=0)


def test_rows_that_share_the_checkpoints_live_step_are_cut_by_iteration(tmp_path):
    """With one env slot a whole rollout can be replayed: iterations 3 and 4 below add no live
    steps. A checkpoint at iteration 3 keeps iteration 3's row and drops iteration 4's, which a
    cut by live steps (both at 256) could not tell apart."""
    path = tmp_path / "metrics.csv"
    lines = [",".join(BASE_COLUMNS)]
    for iteration, live in [(1, 128), (2, 256), (3, 256), (4, 256), (5, 384)]:
        row = {c: "" for c in BASE_COLUMNS}
        row.update(live_steps=str(live), iteration=str(iteration))
        lines.append(",".join(row[c] for c in BASE_COLUMNS))
    path.write_text("\n".join(lines) + "\n")
    truncate_metrics(path, BASE_COLUMNS, iteration=3)
    with open(path, newline="") as f:
        kept = list(csv.DictReader(f))
    assert [(r["iteration"], r["live_steps"]) for r in kept] == [("1", "128"), ("2", "256"), ("3", "256")]
