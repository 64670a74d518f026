# PPO with a recurrent core: a GRU between the Nature CNN and the heads (CleanRL's
# ppo_atari_lstm.py is the model; sipp_pomdp/agent/memory.py), updated on minibatches of whole
# env sequences. The baseline that asks whether a memory does better than the frame stack on
# these POMDPs. It keeps the paper's frame stack of 4 (as PPO+D does with its GRU), so that it
# differs from `ppo` in the core alone.
#   sipp-pomdp train --task goal_occluded_tunnel --agent ppo_gru

base: ppo
ppo: {memory: gru}
