# RND (Random Network Distillation, Burda et al. 2018) on Atari: PPO with an
# intrinsic exploration bonus, with the RND paper's settings as CleanRL's
# ppo_rnd_envpool.py documents them. The game runs under the Machado et al.
# (2018) protocol of sipp_pomdp.atari (sticky actions 0.25, frame-skip 4,
# 84x84 gray, stack of 4, no life-loss terminals, 108,000 frames an episode);
# scores are raw game scores. Fields marked "CleanRL" are ppo_rnd_envpool.py's
# defaults; the others say where they come from. Change any on the command line:
#   sipp-pomdp train --atari Gravitar --agent atari_rnd --set total_steps=500000

total_steps: 500000000    # live agent steps = 2 billion frames at frame-skip 4, the paper's budget (RND paper; CleanRL's benchmark)
num_envs: 128             # envs collected side by side (CleanRL); batch = 128 x 128 = 16,384 steps

env: {}                   # Atari games take no env settings: the protocol is fixed (sipp_pomdp.atari.AtariProtocol)

ppo:
  n_steps: 128            # steps per env per rollout (CleanRL)
  gamma: 0.999            # discount of extrinsic rewards (CleanRL; RND paper)
  gae_lambda: 0.95        # GAE's bias-variance trade-off (CleanRL)
  lr: 1.0e-4              # Adam learning rate (CleanRL)
  anneal_lr: true         # decay the learning rate linearly to 0 over total_steps (CleanRL)
  adam_eps: 1.0e-5        # Adam's epsilon (CleanRL)
  epochs: 4               # passes over each rollout (CleanRL)
  minibatches: 4          # minibatches per pass (CleanRL)
  clip: 0.1               # policy probability-ratio clip (CleanRL)
  value_clip: 0.1         # extrinsic value clip, CleanRL's clip_vloss with clip_coef; the intrinsic value loss is never clipped (CleanRL)
  vf_coef: 0.5            # weight of the value losses (CleanRL)
  ent_coef: 0.001         # weight of the entropy bonus (CleanRL)
  max_grad_norm: 0.5      # clip the global gradient norm (CleanRL)
  norm_adv: true          # normalise advantages per minibatch (CleanRL)
  reward_clip: 1.0        # learn from extrinsic rewards clipped to [-1, 1] (CleanRL, via envpool's reward_clip); logged scores stay raw

replay:                   # SIPP's REPLAY strategy (DESIGN.md)
  enabled: false          # RND alone: no imitation buffer
  buffer_size: 1          # L: episodes kept (the SIPP paper's Atari value, used when enabled)
  prob: 0.1               # epsilon: chance that a slot replays, per rollout segment (or per episode: draw) (SIPP paper, Atari)
  draw: segment           # segment: a slot replays its whole n_steps segment, so about prob of the data is replayed (Algorithm 2, ours with vector envs); episode: draw at each episode boundary (ablation)
  threshold: 0.0          # an episode must have a return above this to be stored (SIPP paper)
  logp: current           # log-probabilities of replayed actions: current (network, SIPP) or zero (PPO+D's p=1)

rnd:                      # Random Network Distillation (Burda et al. 2018)
  enabled: true           # intrinsic reward from the predictor's error on the last frame
  gamma_int: 0.99         # discount of the non-episodic intrinsic return (CleanRL)
  ext_coef: 2.0           # weight of extrinsic advantages (CleanRL)
  int_coef: 1.0           # weight of intrinsic advantages (CleanRL)
  update_proportion: 0.25 # fraction of each minibatch that trains the predictor: 32 / num_envs (CleanRL; RND paper)
  init_steps: 6400        # random-action steps per env to initialise the obs statistics: 50 rollouts x 128 (CleanRL)
  feature_dim: 512        # size of the target's and predictor's output (CleanRL)

train:
  log_every: 1            # iterations (rollout + update) per metrics.csv row
  checkpoint_every: 1000000 # live steps between checkpoints (a killed run resumes from the last one)
  torch_threads: 0        # torch threads for the update; 0 = the cores this process may use (pin with taskset)
  precision: auto         # fp32 | bf16 | auto: bf16 autocast of the CNN trunks where the CPU has AMX-BF16/AVX512-BF16, or on CUDA

overrides: {}             # per-game changes, keyed by game name as given to --atari
