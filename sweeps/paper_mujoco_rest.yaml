# Issue 47, the other five tasks of Figure 7, after sweeps/paper_mujoco.yaml: Pusher as v5
# (Gymnasium refuses Pusher-v4 with mujoco 3 and later), MountainCarContinuous at 100k,
# InvertedPendulum at 300k, the rest at 1M; the same agents and seeds.
#   sipp-pomdp sweep paper_mujoco_rest               # -> runs/paper_mujoco_rest/

gym: [MountainCarContinuous-v0, InvertedPendulum-v4, Humanoid-v4, HumanoidStandup-v4, Pusher-v5]
agents: [ppo_mlp, sipp_match, sil_ppo_mlp, per_ppo_mlp]
seeds: [0, 1, 2]
budget:
  MountainCarContinuous-v0: 100000
  InvertedPendulum-v4: 300000
  Humanoid-v4: 1000000
  HumanoidStandup-v4: 1000000
  Pusher-v5: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
out: runs/paper_mujoco_rest
