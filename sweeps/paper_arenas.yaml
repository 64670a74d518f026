# The SIPP paper's Animal-AI experiment ("Match or Replay", Chaudhary, Behera,
# Mondal): the five tasks, PPO and SIPP's REPLAY, five seeds, the paper's
# budgets (the x-axes of its Figure 9; the presets' own values).
#   sipp-pomdp sweep paper_arenas                                   # all 50 runs
#   sipp-pomdp sweep paper_arenas --steps 20000 --out runs/paper_arenas_20k   # a short try
#   sipp-pomdp sweep paper_arenas --backend ray --address HEAD:6379 # on a cluster (shared out)

tasks: [goal, goal_behind_wall, goal_tunnel, goal_occluded_tunnel, goal_on_wall]
agents: [ppo, sipp_replay]
seeds: [0, 1, 2, 3, 4]
budget:                   # live env steps per run: the x-axes of the paper's Figure 9
  goal: 300000
  goal_behind_wall: 1000000
  goal_tunnel: 1000000
  goal_occluded_tunnel: 2000000
  goal_on_wall: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49): auto gives bf16 on AVX-512-BF16 CPUs only
num_envs: 8               # the presets' value
out: runs/paper_arenas
