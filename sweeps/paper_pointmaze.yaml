# Issue 48: REPLAY on the paper's multi-goal sparse-reward tasks ("Match or Replay", Section 5.4,
# Figure 8): Gymnasium-Robotics' PointMaze, *_Diverse_G (a fixed start, the goal re-drawn) and
# *_Diverse_GR (both re-drawn), at Figure 8's 1M env steps, seeds 0-2 (the paper ran 7). PPO
# (Table 3), SIPP-REPLAY (L 10, epsilon 0.3; 0.1 on Medium_Diverse_G, the preset's override),
# SIL-PPO, and the MuJoCo baselines the paper says it kept: PER-PPO, and MATCH beside REPLAY
# (does replaying whole episodes matter?).
#   sipp-pomdp sweep paper_pointmaze                 # -> runs/paper_pointmaze/, one run per core
#   sipp-pomdp report runs/paper_pointmaze --smooth 10

gym: [PointMaze_Open_Diverse_G-v3, PointMaze_Open_Diverse_GR-v3, PointMaze_Medium_Diverse_G-v3,
      PointMaze_Medium_Diverse_GR-v3, PointMaze_Large_Diverse_G-v3]
agents: [ppo_mlp, sipp_replay_mlp, sil_ppo_mlp, per_ppo_mlp, sipp_match]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
out: runs/paper_pointmaze
