# Issue 46's learning report: ppo_mlp (the paper's Table 3, SB3's PPO defaults) on Hopper-v4 and
# HalfCheetah-v4 at 1M env steps, seeds 0-2, beside Stable-Baselines3's PPO("MlpPolicy") with the
# same values (benchmarks/sb3_mujoco.py trains those). The paper ran 7 seeds.
#   sipp-pomdp sweep mujoco_ppo                     # -> runs/mujoco_ppo/, one run per core
#   sipp-pomdp report runs/mujoco_ppo --smooth 10   # curves, final returns

gym: [Hopper-v4, HalfCheetah-v4]
agents: [ppo_mlp]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
out: runs/mujoco_ppo
