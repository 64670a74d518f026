# SIPP's REPLAY on the state-based tasks: ppo_mlp (Table 3's PPO, the MLP of Section 5.1) with the
# imitation buffer of the paper's PointMaze runs (Section 5.4): the top L = 10 episodes by
# undiscounted return, ties to the newest, each replayed whole at a slot's episode boundary with
# probability epsilon = 0.3, "0.3 for all PointMaze tasks except for PointMaze_Medium_Diverse_G,
# where epsilon = 0.1". Replayed actions are the stored unclipped Gaussian samples; their
# log-probabilities and values come from the current network (sipp_pomdp/agent/replay.py).
#   sipp-pomdp train --gym PointMaze_Medium_Diverse_GR-v3 --agent sipp_replay_mlp

base: ppo_mlp
ppo:
  dual_clip: 3.0          # ours, not the paper's: REPLAY's stored Gaussian actions grow stale as the policy
                          # narrows (log-probabilities down to -200), their ratios overflowed and PointMaze
                          # Open_Diverse_G seed 0 went to NaN at ~540k steps; Ye et al. 2020's dual clip
                          # (c = 3, their value) kept it finite to 1M (docs/state_based.md, "REPLAY on a
                          # Gaussian policy"). Live on-policy samples almost never reach a ratio of 3.
replay:
  enabled: true
                          # also Section 5.4's, and the defaults: buffer_size 10, prob (epsilon) 0.3,
                          # threshold 0 (an episode needs a return above 0 to be stored)
overrides:
  PointMaze_Medium_Diverse_G-v3:
    replay: {prob: 0.1}   # Section 5.4: "based on preliminary experiments"
