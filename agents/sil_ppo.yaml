# SIL-PPO: PPO plus Self-Imitation Learning (Oh et al. 2018, the authors' PPO
# variant), a comparison for SIPP's REPLAY. The steps of every rewarded live
# episode are kept with their discounted return R (50,000 steps, whole oldest
# episodes evicted first: 1.06 GB of 84x84 RGB frames when full); after each
# PPO update, 10 minibatches of 512 stored steps, drawn by priority
# clip(R - V, 0, 1)^0.6, train the policy and value towards the steps whose
# return beat the value, with the SIL loss x 0.1. The values are those of the
# authors' code (junhyukoh/self-imitation-learning: ppo2_sil.py,
# run_mujoco_sil.py, self_imitation.py), each cited beside its field in
# sipp_pomdp/agent/config.py (SILConfig); the PPO settings are the SIPP paper's
# for the Animal-AI tasks (ARENAS.md). Every other field's default and source
# is in sipp_pomdp/agent/config.py (ppo, replay, rnd, sil) or
# sipp_pomdp/run/config.py (env, train, the budget). Change any on the command
# line:
#   sipp-pomdp train --task goal --agent sil_ppo --set sil.updates=4

base: ppo                 # the ppo preset, its task overrides included
sil: {enabled: true}      # keep the rewarded episodes' steps and imitate those that beat the value
