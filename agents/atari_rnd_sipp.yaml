# RND + SIPP on Atari (the SIPP paper's appendix): the atari_rnd agent with
# SIPP's REPLAY. The imitation buffer keeps the best episode so far by
# extrinsic return only; replayed steps get intrinsic rewards from the current
# predictor. PPO and RND settings are the RND paper's as CleanRL's
# ppo_rnd_envpool.py documents them, REPLAY's the SIPP paper's for Atari (all
# in atari_rnd.yaml). Change any on the command line:
#   sipp-pomdp train --atari Gravitar --agent atari_rnd_sipp --set total_steps=500000

base: atari_rnd           # the atari_rnd preset
replay: {enabled: true}   # replay the best episode so far
