"""Every command fails on bad input in one line with exit code 1 or 2, never a traceback,
and before any work or any output file (issue 17)."""

import subprocess
import sys

import pytest

BAD_ARENA = "arenas:\n  0: !Arena\n    items:\n    - !Item {name: GoldenGoal}\n"
UNWRITABLE = "/proc/sipp-pomdp-test"  # not writable, even by root

COMMANDS = {
    "train-unknown-object": ["train", "--arena", "{tmp}/bad.yaml", "--run-dir", "{tmp}/run"],
    "train-unwritable-run-dir": ["train", "--task", "goal", "--run-dir", f"{UNWRITABLE}/run"],
    "train-run-dir-under-a-file": ["train", "--task", "goal", "--run-dir", "{tmp}/bad.yaml/run"],
    "train-bogus-device": ["train", "--task", "goal", "--device", "bogus", "--run-dir", "{tmp}/run"],
    "train-frame-skip-0": ["train", "--task", "goal", "--set", "env.frame_skip=0", "--run-dir", "{tmp}/run"],
    "train-bad-reward": ["train", "--task", "goal", "--set", "env.reward=points", "--run-dir", "{tmp}/run"],
    "train-env-workers-negative": ["train", "--task", "goal", "--env-workers", "-1", "--run-dir", "{tmp}/run"],
    "evaluate-unknown-task": ["evaluate", "random", "--task", "nosuchtask"],
    "evaluate-not-a-checkpoint": ["evaluate", "/etc/passwd"],
    "evaluate-unwritable-output": ["evaluate", "random", "--task", "goal", "--output", f"{UNWRITABLE}/r.json"],
    "record-unwritable-out": ["record", "random", "--task", "goal", "--out", f"{UNWRITABLE}/v.mp4"],
    "record-fps-0": ["record", "random", "--task", "goal", "--fps", "0", "--out", "{tmp}/view.png"],
    "show-arena-index-99": ["arena", "show", "goal", "--arena-index", "99", "--out", "{tmp}/view.png"],
    "show-size-0": ["arena", "show", "goal", "--size", "0", "--out", "{tmp}/view.png"],
    "show-size-100000": ["arena", "show", "goal", "--size", "100000", "--out", "{tmp}/view.png"],
    "show-unwritable-out": ["arena", "show", "goal", "--out", f"{UNWRITABLE}/view.png"],
    "show-bad-file": ["arena", "show", "{tmp}/bad.yaml", "--out", "{tmp}/view.png"],
}


@pytest.mark.parametrize("argv", COMMANDS.values(), ids=COMMANDS.keys())
def test_bad_command_lines_fail_in_one_line(argv, tmp_path):
    (tmp_path / "bad.yaml").write_text(BAD_ARENA)
    argv = [a.format(tmp=tmp_path) for a in argv]
    result = subprocess.run([sys.executable, "-m", "sipp_pomdp", *argv], capture_output=True, text=True,
                            timeout=120)
    lines = result.stderr.strip().splitlines()
    assert result.returncode in (1, 2), result.stderr
    assert "Traceback" not in result.stderr + result.stdout
    assert len(lines) == 1 and len(lines[0]) < 1000, result.stderr
    assert sorted(p.name for p in tmp_path.iterdir()) == ["bad.yaml"]  # nothing written, no run dir, no PNG
