# PPO + RND on the arenas: the SIPP paper's PPO settings for the Animal-AI
# tasks (values listed in ARENAS.md) with Random Network Distillation's
# intrinsic exploration bonus (Burda et al. 2018) on the newest RGB frame.
# Every field's default and source is in sipp_pomdp/agent/config.py (ppo,
# replay, rnd) or sipp_pomdp/run/config.py (env, train, the budget); this
# preset states what differs. Change any on the command line:
#   sipp-pomdp train --task goal_behind_wall --agent rnd --set rnd.int_coef=0.5

base: ppo                 # the ppo preset, its task overrides included

rnd:
  enabled: true           # intrinsic reward from the predictor's error on the last (RGB) frame
  update_proportion: 1.0  # fraction of each minibatch that trains the predictor: 32 / num_envs, at most 1 (Burda et al.)
  init_steps: 1000        # random-action steps per slot to initialise the obs statistics (ours: one 1000-step episode)
