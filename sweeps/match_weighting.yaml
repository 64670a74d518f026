# Issue 47: MATCH's map from transport scores to draw probabilities, the one choice the paper does
# not make: the default softmax (sipp_match) against rank-based weights, at the default xi 0.2, on
# Hopper, 3 seeds (the softmax cells are sweeps/paper_mujoco.yaml's Hopper sipp_match ones).
#   sipp-pomdp sweep match_weighting                 # -> runs/match_weighting/

gym: [Hopper-v4]
agents: [sipp_match]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
  match.weighting: [rank]
out: runs/match_weighting
