# Issue 47, Figure 10's ablation on Hopper: xi (match.prob) in {0.1, 0.2, 0.3, 0.5, 1.0}, the high
# values testing the paper's "greedy imitation results in sub-optimal performance"; 3 seeds. The
# xi = 0.2 row is sweeps/paper_mujoco.yaml's Hopper sipp_match cells (0.2 is sipp_match's default,
# so their resolved config is the one a match.prob=0.2 cell would train), so this grid runs the
# other four values only. The probability map's alternative (rank-based) at the default xi is
# sweeps/match_weighting.yaml.
#   sipp-pomdp sweep match_ablation                  # -> runs/match_ablation/
#   sipp-pomdp report runs/match_ablation runs/paper_mujoco/Hopper-v4-sipp_match-seed* --by match.prob --smooth 10

gym: [Hopper-v4]
agents: [sipp_match]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49); the MLP presets' value too
  match.prob: [0.1, 0.3, 0.5, 1.0]
out: runs/match_ablation
