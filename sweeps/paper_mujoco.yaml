# Issue 47: MATCH against the paper's baselines on its MuJoCo tasks ("Match or Replay", Figure 7),
# at Figure 7's x-axes, seeds 0-2 (the paper ran 7): PPO (Table 3), SIPP-MATCH, SIL-PPO and
# PER-PPO. The first five tasks first (about 50M env steps, several hours of both cores), then
# the other five (sweeps/paper_mujoco_rest.yaml). SVPG-PPO, the paper's fourth baseline, is not built.
#   sipp-pomdp sweep paper_mujoco                    # -> runs/paper_mujoco/, one run per core
#   sipp-pomdp report runs/paper_mujoco --smooth 10

gym: [Hopper-v4, HalfCheetah-v4, Walker2d-v4, Ant-v4, InvertedDoublePendulum-v4]
agents: [ppo_mlp, sipp_match, sil_ppo_mlp, per_ppo_mlp]
seeds: [0, 1, 2]
budget:
  Hopper-v4: 1000000
  HalfCheetah-v4: 1000000
  Walker2d-v4: 1000000
  Ant-v4: 1000000
  InvertedDoublePendulum-v4: 300000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
out: runs/paper_mujoco
