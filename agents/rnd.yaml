# PPO + RND on the arenas: the SIPP paper's PPO settings for the Animal-AI
# tasks (values listed in ARENAS.md) with Random Network Distillation's
# intrinsic exploration bonus (Burda et al. 2018) on the newest RGB frame.
# Fields marked "paper" are the SIPP paper's, "Burda et al." the RND paper's;
# the others are ours and say where they come from. Change any on the command line:
#   sipp-pomdp train --task goal_behind_wall --agent rnd --set rnd.int_coef=0.5

total_steps: 2000000      # live env steps to train for: the budget and every curve's x-axis (paper: 1-2M)
num_envs: 8               # env slots collected side by side (ours: one per ~50 steps/s of CPU rendering)

env:                      # arena env settings (an Atari game uses the fixed Machado et al. protocol instead)
  decision_period: 3      # physics frames (0.02 s) per Animal-AI step (Animal-AI's default)
  frame_skip: 2           # Animal-AI steps per agent step (paper): 6 frames = 0.12 s
  max_steps: 1000         # agent steps before an episode is cut (paper)
  reward: binary          # binary: 1 for reaching the goal, else 0 (paper); animalai: Animal-AI's own rewards
  quality: fast           # renderer settings: fast for training, high for figures
  frame_stack: 4          # frames per observation (paper)

ppo:
  n_steps: 128            # steps per slot per rollout; batch = n_steps x num_envs (ours: CleanRL's Atari value)
  gamma: 0.99             # discount of extrinsic rewards (paper)
  gae_lambda: 0.95        # GAE's bias-variance trade-off (paper)
  lr: 1.0e-4              # Adam learning rate (paper)
  anneal_lr: false        # decay the learning rate linearly to 0 over total_steps (ours: off, as in the paper)
  adam_eps: 1.0e-5        # Adam's epsilon (CleanRL)
  epochs: 4               # passes over each rollout (paper)
  minibatches: 7          # minibatches per pass (paper)
  clip: 0.15              # policy probability-ratio clip (paper)
  value_clip: 0.15        # how far the extrinsic value may move from its collection-time estimate; null = no clip (paper); the intrinsic value loss is never clipped (CleanRL)
  vf_coef: 0.1            # weight of the value losses, extrinsic and intrinsic (paper)
  ent_coef: 0.02          # weight of the entropy bonus (paper)
  max_grad_norm: 0.5      # clip the global gradient norm (ours: the baselines/CleanRL value)
  norm_adv: true          # normalise advantages per minibatch (CleanRL)
  reward_clip: null       # clip extrinsic rewards to [-c, c] for learning only; null = raw (binary tasks)

replay:                   # SIPP's REPLAY strategy (DESIGN.md)
  enabled: false          # plain PPO: no imitation buffer
  buffer_size: 10         # L: episodes kept, the highest returns so far (paper)
  prob: 0.3               # epsilon: chance that a slot replays, per rollout segment (or per episode: draw) (paper)
  draw: segment           # segment: a slot replays its whole n_steps segment, so about prob of the data is replayed (Algorithm 2, ours with vector envs); episode: draw at each episode boundary (ablation)
  threshold: 0.0          # an episode must have a return above this to be stored (paper)
  logp: current           # log-probabilities of replayed actions: current (network, SIPP) or zero (PPO+D's p=1)

rnd:                      # Random Network Distillation (Burda et al. 2018)
  enabled: true           # intrinsic reward from the predictor's error on the last (RGB) frame
  gamma_int: 0.99         # discount of the non-episodic intrinsic return (Burda et al.)
  ext_coef: 2.0           # weight of extrinsic advantages (Burda et al.)
  int_coef: 1.0           # weight of intrinsic advantages (Burda et al.)
  update_proportion: 1.0  # fraction of each minibatch that trains the predictor: 32 / num_envs, at most 1 (Burda et al.)
  init_steps: 1000        # random-action steps per slot to initialise the obs statistics (ours: one 1000-step episode)
  feature_dim: 512        # size of the target's and predictor's output (Burda et al.)

train:
  log_every: 1            # iterations (rollout + update) per metrics.csv row
  checkpoint_every: 100000  # live steps between checkpoints (a killed run resumes from the last one)
  torch_threads: 0        # torch threads for the update; 0 = the cores this process may use (pin with taskset)
  precision: auto         # fp32 | bf16 | auto: bf16 autocast of the CNN trunks where the CPU has AMX-BF16/AVX512-BF16, or on CUDA

overrides:                # per-task changes, keyed by task, game or arena-file stem, applied over the above
  goal:
    total_steps: 1000000  # the easiest task: the paper's lower budget
