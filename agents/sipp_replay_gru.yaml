# SIPP's REPLAY with ppo_gru's recurrent PPO. A replayed episode runs its own hidden state from
# zero at its first stored step and carries it through the episode, across rollouts; the paused
# live episode keeps its own (zero: a slot pauses only at its live episode's reset; see
# sipp_pomdp/agent/memory.py).
# Frame stack: the paper's 4, as `ppo_gru` and `sipp_replay` (so that it differs from
# `sipp_replay` in the core alone and from `ppo_gru` in REPLAY alone); stored episodes are
# single frames, re-stacked on playback either way.
#   sipp-pomdp train --task goal_occluded_tunnel --agent sipp_replay_gru

base: sipp_replay         # the sipp_replay preset (ppo + REPLAY), its task overrides included
ppo:
  memory: gru             # as ppo_gru
