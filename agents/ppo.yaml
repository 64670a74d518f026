# PPO from pixels with the SIPP paper's settings for the Animal-AI tasks
# ("Match or Replay", Chaudhary, Behera, Mondal; the values are listed in
# ARENAS.md). Those settings are the defaults, so this preset states only its
# per-task changes: every field, its default and where the value comes from
# ("paper" = the paper's) is in the dataclasses of sipp_pomdp/agent/config.py
# (ppo, replay, rnd) and sipp_pomdp/run/config.py (env, train, the budget).
# Any field can be changed on the command line:
#   sipp-pomdp train --task goal --agent ppo --set ppo.lr=3e-4

overrides:                # per-task changes, keyed by task, game or arena-file stem, applied over the above
  # the budgets: the x-axes of the paper's Figure 9 (goal 300k, goal-behind-wall 1M, goal-tunnel
  # 1M, goal-occluded-tunnel 2M = the default total_steps, goal-on-wall 1M live steps)
  goal:
    total_steps: 300000     # Figure 9, goal panel
  goal_behind_wall:
    total_steps: 1000000    # Figure 9, goal-behind-wall panel
  goal_tunnel:
    total_steps: 1000000    # Figure 9, goal-tunnel panel
  goal_on_wall:
    total_steps: 1000000    # Figure 9, goal-on-wall panel (its axis ends at 1M)
