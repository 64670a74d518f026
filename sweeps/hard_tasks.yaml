# Issue 23: where REPLAY should matter, the tasks a random policy almost never solves
# (goal_on_wall 2%, goal_occluded_tunnel 10% of episodes). goal_on_wall at the paper's budget
# (1M live steps, "Match or Replay" Figure 9), then goal_occluded_tunnel at 1M (half the
# paper's 2M); seeds 0-2; PPO, SIPP-REPLAY and SIL-PPO. Cells start task by task, seed by seed (all agents of seed 0 first),
# so a grid stopped part-way compares like with like. Checkpoints every 20k live steps.
#   sipp-pomdp sweep hard_tasks                       # -> runs/hard_tasks/, resumes when re-run
#   sipp-pomdp report runs/hard_tasks --smooth 10

tasks: [goal_on_wall, goal_occluded_tunnel]
agents: [ppo, sipp_replay, sil_ppo]   # sil_ppo: the paper's SIL-PPO baseline (issue 27)
seeds: [0, 1, 2]
budget:
  goal_on_wall: 1000000
  goal_occluded_tunnel: 1000000
set:
  train.precision: fp32     # one precision per grid (issue 49): auto gives bf16 on AVX-512-BF16 CPUs only
  train.checkpoint_every: 20000
num_envs: 8
out: runs/hard_tasks
