# SIPP + RND on the arenas: SIPP's REPLAY (imitation buffer of the best
# episodes by extrinsic return, replayed as if the current policy had played
# them) together with Random Network Distillation's intrinsic bonus (Burda et
# al. 2018); replayed steps get intrinsic rewards from the current predictor.
# PPO and REPLAY settings are the SIPP paper's for the Animal-AI tasks
# (ARENAS.md). Every field's default and source is in
# sipp_pomdp/agent/config.py (ppo, replay, rnd) or sipp_pomdp/run/config.py
# (env, train, the budget). Change any on the command line:
#   sipp-pomdp train --task goal_tunnel --agent rnd_sipp --set replay.prob=0.5

base: rnd                 # the rnd preset (PPO + RND), its task overrides included
replay: {enabled: true}   # keep the best episodes and replay them
