# Issue 48, Figure 11's ablation: REPLAY's epsilon (replay.prob) in {0.1, 0.3, 0.5} on
# PointMaze_Medium_Diverse_GR-v3, 1M env steps, 3 seeds.
#   sipp-pomdp sweep pointmaze_epsilon               # -> runs/pointmaze_epsilon/

gym: [PointMaze_Medium_Diverse_GR-v3]
agents: [sipp_replay_mlp]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
  replay.prob: [0.1, 0.3, 0.5]
out: runs/pointmaze_epsilon
