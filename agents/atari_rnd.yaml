# RND (Random Network Distillation, Burda et al. 2018) on Atari: PPO with an
# intrinsic exploration bonus, with the RND paper's settings as CleanRL's
# ppo_rnd_envpool.py documents them. The game runs under the Machado et al.
# (2018) protocol of sipp_pomdp.atari (sticky actions 0.25, frame-skip 4,
# 84x84 gray, stack of 4, no life-loss terminals, 108,000 frames an episode);
# scores are raw game scores. This preset states what differs from the
# defaults (the arena settings; each field's meaning is in
# sipp_pomdp/agent/config.py and sipp_pomdp/run/config.py). Fields marked
# "CleanRL" are ppo_rnd_envpool.py's defaults; the others say where they come
# from. Every field not stated here is CleanRL's value too (n_steps,
# gae_lambda, lr, adam_eps, epochs, max_grad_norm, norm_adv; gamma_int,
# ext_coef, int_coef, update_proportion = 32 / num_envs, init_steps,
# feature_dim; REPLAY's threshold, draw, logp).
# Change any on the command line:
#   sipp-pomdp train --atari Gravitar --agent atari_rnd --set total_steps=500000

total_steps: 500000000    # live agent steps = 2 billion frames at frame-skip 4, the paper's budget (RND paper; CleanRL's benchmark)
num_envs: 128             # envs collected side by side (CleanRL); batch = 128 x 128 = 16,384 steps

env: null                 # Atari games take no env settings: the protocol is fixed (sipp_pomdp.atari.AtariProtocol)

ppo:
  gamma: 0.999            # discount of extrinsic rewards (CleanRL; RND paper)
  anneal_lr: true         # decay the learning rate linearly to 0 over total_steps (CleanRL)
  minibatches: 4          # minibatches per pass (CleanRL)
  clip: 0.1               # policy probability-ratio clip (CleanRL)
  value_clip: 0.1         # extrinsic value clip, CleanRL's clip_vloss with clip_coef; the intrinsic value loss is never clipped (CleanRL)
  vf_coef: 0.5            # weight of the value losses (CleanRL)
  ent_coef: 0.001         # weight of the entropy bonus (CleanRL)
  reward_clip: 1.0        # learn from extrinsic rewards clipped to [-1, 1] (CleanRL, via envpool's reward_clip); logged scores stay raw

replay:                   # SIPP's REPLAY strategy, used when enabled (atari_rnd_sipp)
  buffer_size: 1          # L: episodes kept (the SIPP paper's Atari value)
  prob: 0.1               # epsilon: chance that a slot replays (SIPP paper, Atari)

rnd:
  enabled: true           # intrinsic reward from the predictor's error on the last frame

train:
  checkpoint_every: 1000000 # live steps between checkpoints (a killed run resumes from the last one)
