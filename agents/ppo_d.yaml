# PPO+D (Libardi et al. 2021, "Guiding Exploration by Pre-existing Knowledge Without Modifying
# Reward"), from which SIPP adapts REPLAY, with its Animal-AI settings where they differ from ours:
# compsciencelab/pytorchrl, code_examples/train_animalai/ppod/conf.yaml (commit 011d3b7).
# Its own values equal to ours, not restated: rho 0.3 (replay.prob), clip_param 0.15, ppo_epoch 4,
# gae_lambda 0.95, value_loss_coef 0.1, entropy_coef 0.02, lr 1e-4, max_grad_norm 0.5,
# frame_skip 2 (env.frame_skip), frame_stack 4. Its 14 env processes are our 8 (num_envs: a
# 2-core CPU renders 8); phi 0.0 there (no value-based demos) is our threshold-ranked buffer.
# Frame stack: theirs is 4 with the GRU, the paper's 4 too, so it is kept (not restated).
# A rollout is 8 x 1000 steps: about 0.7 GB of 84x84x3 stacks of 4 in the rollout storage.
#   sipp-pomdp train --task goal_occluded_tunnel --agent ppo_d

base: sipp_replay         # REPLAY: whole stored episodes replace live ones with probability 0.3 (rho)
ppo:
  gamma: 0.998            # conf.yaml gamma
  minibatches: 6          # conf.yaml num_mini_batch
  n_steps: 1000           # conf.yaml num_steps: rollouts of 1000 steps
  memory: gru             # conf.yaml recurrent_nets: True (a GRU in pytorchrl's CNN policy)
replay:
  logp: zero              # ppod_buffer: a demo action's old log-probability is 0, so the ratio is pi(a|s)
