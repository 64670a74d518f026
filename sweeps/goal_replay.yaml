# Issue 22's learning benchmark: PPO against SIPP's REPLAY (whole replays, the paper's FIFO ties)
# on `goal`, 3 seeds each, at the paper's budget for this task: 300k live steps (the x-axis of
# "Match or Replay"'s Figure 9, goal panel). Checkpoints every 20k live steps, so that a stop
# loses little; the same command resumes the grid.
#   sipp-pomdp sweep goal_replay                    # -> runs/goal_replay/, two runs at once on 2 cores
#   sipp-pomdp report runs/goal_replay --smooth 10  # curves, finals, P(REPLAY > PPO)

tasks: [goal]
agents: [ppo, sipp_replay]
seeds: [0, 1, 2]
budget: 300000
set:
  train.precision: fp32     # one precision per grid (issue 49): auto gives bf16 on AVX-512-BF16 CPUs only
  train.checkpoint_every: 20000
num_envs: 8               # the presets' value
out: runs/goal_replay
