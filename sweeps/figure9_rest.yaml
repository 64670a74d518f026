# Issue 49: Figure 9's two unmeasured panels ("Match or Replay", Section 5.3): goal behind a wall
# and goal in a transparent tunnel, at the figure's 1M live steps, PPO (the paper's baseline on the
# arenas) and SIPP-REPLAY, seeds 0-2 (the paper ran 5). About 12M live steps: 9-18 hours of one
# 2-core machine. Cells start task by task, seed by seed (all agents of seed 0 first), so a grid
# stopped part-way compares like with like. Checkpoints every 20k live steps; one precision.
#   sipp-pomdp sweep figure9_rest                    # -> runs/figure9_rest/, one run per core, resumes when re-run
#   sipp-pomdp report runs/goal_replay runs/hard_tasks runs/figure9_rest --smooth 10

tasks: [goal_behind_wall, goal_tunnel]
agents: [ppo, sipp_replay]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.checkpoint_every: 20000
  train.precision: fp32     # one precision per grid (issue 49): auto gives bf16 on AVX-512-BF16 CPUs only
num_envs: 8               # the presets' value
out: runs/figure9_rest
