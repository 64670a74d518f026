# PPO with a recurrent core: a GRU between the Nature CNN and the heads (CleanRL's
# ppo_atari_lstm.py is the model; sipp_pomdp/agent/memory.py), updated on minibatches of whole
# env sequences, the hidden state zero at each episode's start. The baseline that asks whether a
# memory does better than the frame stack alone on these POMDPs.
# Frame stack: it keeps the paper's 4 (env.frame_stack, not restated), as PPO+D does with its GRU
# (pytorchrl's Animal-AI conf.yaml: frame_stack 4, recurrent_nets True), so that it differs from
# `ppo` in the core alone: the stack gives the CNN motion within 4 frames, the GRU what lies
# further back. `--set env.frame_stack=1` asks what the GRU does alone.
#   sipp-pomdp train --task goal_occluded_tunnel --agent ppo_gru

base: ppo                 # the ppo preset, its task overrides included
ppo:
  memory: gru             # a GRU cell on the CNN's 512 features (none | gru | lstm)
