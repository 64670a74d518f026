#!/bin/bash
# Issue 24's quiet measurement: bench train before (31a2959, the code before this session) and after (main), then bench learner.
export MUJOCO_GL=egl
PY=/work/main/.venv/bin/python
O=/root/sipp-bench/bench24; mkdir -p $O
lscpu | grep -E "Model name|Flags" > $O/lscpu.txt
cd /root/sipp-bench/code2 && PYTHONPATH=/root/sipp-bench/code2 $PY -m sipp_pomdp bench train --iterations 3 --variants ours sb3 --json $O/train_before.json > $O/train_before.txt 2>&1
cd /work/main && PYTHONPATH=/work/main $PY -m sipp_pomdp bench train --iterations 3 --variants ours sb3 ours+replay ours+sil ours+gru ppo_d --json $O/train_after.json > $O/train_after.txt 2>&1
cd /work/main && PYTHONPATH=/work/main $PY -m sipp_pomdp bench learner --repeats 9 --json $O/learner.json > $O/learner.txt 2>&1
cd /work/main && PYTHONPATH=/work/main $PY -m sipp_pomdp bench learner --repeats 9 --threads 1 --levers s2d no-reuse index contiguous cell > $O/levers1.txt 2>&1
echo done > $O/DONE
