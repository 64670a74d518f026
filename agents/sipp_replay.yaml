# SIPP's REPLAY agent: PPO plus an imitation buffer whose best episodes are
# replayed as if the current policy had played them, with the SIPP paper's
# settings for the Animal-AI tasks ("Match or Replay", Chaudhary, Behera,
# Mondal; ARENAS.md). Every field's default and source is in
# sipp_pomdp/agent/config.py (ppo, replay, rnd) or sipp_pomdp/run/config.py
# (env, train, the budget). Any field can be changed on the command line:
#   sipp-pomdp train --task goal --agent sipp_replay --set replay.prob=0.5

base: ppo                 # the ppo preset, its task overrides included
replay: {enabled: true}   # keep the best episodes and replay them
