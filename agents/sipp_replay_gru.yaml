# SIPP's REPLAY with a recurrent PPO (ppo_gru's GRU): a replayed episode runs its own hidden
# state from zero at its first stored step and carries it through the episode, across rollouts;
# the paused live episode keeps its own (sipp_pomdp/agent/memory.py). Frame stack 4, as `ppo_gru`.

base: sipp_replay
ppo: {memory: gru}
