#!/usr/bin/env bash
# The GPU machine check: one prepared script for the day a GPU machine is lent
# (it finishes in under 8 minutes on a 16-core machine with one GPU).
#
#   bash benchmarks/gpu_check.sh OUT            # the full check
#   bash benchmarks/gpu_check.sh --smoke OUT    # the same steps at a toy size, on any machine (CI runs it)
#
# Everything goes under OUT: machine.txt (CPU, GPU, driver, GL renderer, torch), bench_env.{txt,csv}
# (env steps/s, one process per core), bench_learner.{txt,json} (each network's GFLOPS beside the
# device's matmul peak), bench_train.{txt,json} (training steps/s on the GPU beside SB3),
# learning_goal/ (PPO vs SIPP-REPLAY on goal, as many seeds as the cores hold, stopped at a time limit
# and resumable with the same command). Rendering uses EGL: on NVIDIA through its EGL vendor library,
# elsewhere Mesa's llvmpipe; machine.txt says which drew the frames.
set -euo pipefail
cd "$(dirname "$0")/.."
SMOKE=0
if [ "${1:-}" = "--smoke" ]; then SMOKE=1; shift; fi
OUT="${1:-gpu_check}"
PY="${PYTHON:-.venv/bin/python}"
export MUJOCO_GL="${MUJOCO_GL:-egl}"
mkdir -p "$OUT"
CORES=$(nproc)
DEVICE=cpu
if "$PY" -c "import torch, sys; sys.exit(0 if torch.cuda.is_available() else 1)" 2>/dev/null; then DEVICE=cuda; fi
echo "gpu_check: device $DEVICE, $CORES cores, output in $OUT$( [ $SMOKE = 1 ] && echo ' (smoke size)')"

{
  echo "date: $(date -u +%FT%TZ)"
  echo "cpu: $(lscpu | sed -n 's/^Model name: *//p') ($CORES cores; bf16 flags: $(grep -o -w -E 'amx_bf16|avx512_bf16' /proc/cpuinfo | sort -u | tr '\n' ' '))"
  if command -v nvidia-smi >/dev/null 2>&1; then
    echo "gpu: $(nvidia-smi --query-gpu=name,memory.total,driver_version --format=csv,noheader | paste -sd ';')"
  else
    echo "gpu: none (no nvidia-smi)"
  fi
  "$PY" - <<'PY'
import torch
from sipp_pomdp.arena import gl
ctx, backend = gl.create_context(64, 64)
print(f"torch: {torch.__version__}, cuda {torch.version.cuda}, available {torch.cuda.is_available()}"
      + (f" ({torch.cuda.get_device_name(0)})" if torch.cuda.is_available() else ""))
print(f"GL: {backend}, renderer {gl.renderer_in_use()}")
ctx.free()
PY
} | tee "$OUT/machine.txt"

if [ $SMOKE = 1 ]; then
  ENV_ARGS=(--tasks goal --steps 50 --rounds 1 --processes "$CORES" --seconds 1 --vector 2 --vector-steps 20)
  LEARNER_ARGS=(--num-envs 2 --repeats 1)
  TRAIN_ARGS=(--num-envs 2 --n-steps 32 --iterations 1 --variants ours ours-fp32)
  LEARN_ARGS=(--steps 256 --seeds 0 --num-envs 2 --parallel 1 --time-limit 120 --set ppo.n_steps=64 --set ppo.epochs=1)
else
  ENV_ARGS=(--steps 1000 --rounds 2 --processes "$CORES" --seconds 10 --vector 2 8 16 --vector-steps 300)
  LEARNER_ARGS=(--repeats 7)
  TRAIN_ARGS=(--iterations 3 --variants ours ours-fp32 ours+gru sb3)
  # as many seeds as the cores hold at 2 cores a run, both agents, for about 4 minutes
  SEEDS=$(( CORES / 4 > 0 ? CORES / 4 : 1 ))
  LEARN_ARGS=(--steps 300000 --seeds $(seq 0 $((SEEDS - 1))) --parallel $(( SEEDS * 2 )) --time-limit 240)
fi

"$PY" -m sipp_pomdp bench env "${ENV_ARGS[@]}" --csv "$OUT/bench_env.csv" | tee "$OUT/bench_env.txt"
"$PY" -m sipp_pomdp bench learner --device "$DEVICE" "${LEARNER_ARGS[@]}" --json "$OUT/bench_learner.json" \
  | tee "$OUT/bench_learner.txt"
"$PY" -m sipp_pomdp bench train --device "$DEVICE" "${TRAIN_ARGS[@]}" --json "$OUT/bench_train.json" \
  | tee "$OUT/bench_train.txt"
"$PY" benchmarks/learning_goal.py --out "$OUT/learning_goal" --device "$DEVICE" "${LEARN_ARGS[@]}" \
  | tee "$OUT/learning_goal.txt"
echo "gpu_check: done; results in $OUT"
