#!/usr/bin/env bash
# The main job, end to end on a fresh machine: install, look at the five tasks,
# train PPO+REPLAY (SIPP) briefly on `goal`, and evaluate the trained model.
# STEPS=200000 bash scripts/quickstart.sh trains longer (default 20000 live steps).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/setup.sh
export MUJOCO_GL="${MUJOCO_GL:-egl}"
OUT=runs/quickstart
mkdir -p "$OUT"
for task in goal goal_behind_wall goal_tunnel goal_occluded_tunnel goal_on_wall; do
  .venv/bin/sipp-pomdp arena show "$task" --out "$OUT/view_$task.png"
done
RUN="$OUT/goal-sipp_replay-seed0"
if [ -f "$RUN/final.pt" ]; then
  echo "quickstart: $RUN already trained; evaluating it again"
elif [ -d "$RUN" ]; then
  .venv/bin/sipp-pomdp train --resume "$RUN"
else
  .venv/bin/sipp-pomdp train --task goal --agent sipp_replay --seed 0 --steps "${STEPS:-20000}" \
    --num-envs 8 --run-dir "$RUN"
fi
.venv/bin/sipp-pomdp evaluate "$RUN" --episodes 16
