# Issue 50: does an explorer with REPLAY learn goal on wall? RND alone and RND + SIPP-REPLAY
# (rnd_sipp: the arena REPLAY, epsilon 0.3 and L 10, with RND's own fields from Burda et al.; the
# extrinsic gamma stays the paper's 0.99). The paper ran RND + SIPP on Atari only (Appendix A,
# epsilon 0.1 and a buffer of 1) and has no arena figure for it. Seed 0 of both first, to 300k live
# steps (--steps 300000 on the two cells); the grid goes on to 1M with seeds 0-2 only if one of
# them has a success by then (docs/results.md, "Goal on wall").
#   sipp-pomdp sweep goal_on_wall_explore             # -> runs/goal_on_wall_explore/, resumes when re-run

tasks: [goal_on_wall]
agents: [rnd, rnd_sipp]
seeds: [0, 1, 2]
budget: 1000000
set:
  train.checkpoint_every: 20000
  train.precision: fp32     # one precision per grid (issue 49)
num_envs: 8               # the presets' value
out: runs/goal_on_wall_explore
