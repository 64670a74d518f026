"""benchmarks/gpu_check.sh at its smoke size: the prepared GPU check works the first time a GPU
machine is lent, because every step of it already runs here, on the CPU."""

import json
import os
import subprocess
import sys
from pathlib import Path

REPO = Path(__file__).resolve().parents[1]


def test_gpu_check_smoke_runs_every_step_and_writes_its_results(tmp_path):
    out = tmp_path / "check"
    env = {**os.environ, "PYTHON": sys.executable, "PYTHONPATH": str(REPO)}
    result = subprocess.run(["bash", str(REPO / "benchmarks" / "gpu_check.sh"), "--smoke", str(out)],
                            capture_output=True, text=True, timeout=900, env=env)
    assert result.returncode == 0, result.stdout[-3000:] + result.stderr[-3000:]
    machine = (out / "machine.txt").read_text()
    assert "GL: egl, renderer" in machine and "torch:" in machine
    assert "goal" in (out / "bench_env.csv").read_text()
    learner = json.loads((out / "bench_learner.json").read_text())
    assert learner["results"]["actor-critic"]["update_gflops"] > 0 and learner["peak_gflops"]["fp32"] > 0
    train = json.loads((out / "bench_train.json").read_text())
    assert train["results"]["ours"]["agent_steps_per_s"] > 0 and train["precision"] in ("fp32", "bf16")
    runs = sorted(p.name for p in (out / "learning_goal").iterdir() if p.is_dir() and p.name.startswith("goal-"))
    assert runs == ["goal-ppo-seed0", "goal-sipp_replay-seed0"]
    for run in runs:
        assert (out / "learning_goal" / run / "final.pt").is_file()
    assert (out / "learning_goal" / "summary.json").is_file()
