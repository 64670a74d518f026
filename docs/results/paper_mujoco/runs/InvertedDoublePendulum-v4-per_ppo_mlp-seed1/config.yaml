env:
  kind: gym
  name: InvertedDoublePendulum-v4
  kwargs: {}
  frame_stack: 1
agent:
  name: per_ppo_mlp
  ppo:
    n_steps: 2048
    gamma: 0.99
    gae_lambda: 0.95
    lr: 0.0003
    anneal_lr: false
    adam_eps: 1.0e-05
    epochs: 10
    minibatches: 32
    clip: 0.2
    dual_clip: null
    value_clip: null
    vf_coef: 1.0
    ent_coef: 0.0
    max_grad_norm: 0.5
    norm_adv: true
    reward_clip: null
    memory: none
  replay:
    enabled: false
    buffer_size: 10
    prob: 0.3
    draw: episode
    ties: newest
    threshold: 0.0
    logp: current
    action: sampled
    seed_episodes: null
  rnd:
    enabled: false
    gamma_int: 0.99
    ext_coef: 2.0
    int_coef: 1.0
    update_proportion: 0.25
    init_steps: 6400
    feature_dim: 512
  sil:
    enabled: false
    buffer_steps: 50000
    updates: 10
    batch_size: 512
    min_steps: 100
    alpha: 0.6
    beta: 0.1
    clip: 1.0
    value_coef: 0.01
    max_nlogp: 100.0
    min_batch: 64
    loss_coef: 0.1
    reward_threshold: 0.0
  match:
    enabled: false
    prob: 0.2
    embedding: raw
    cost: cosine
    weighting: softmax
    temperature: 0.1
    sinkhorn_reg: 0.05
    sinkhorn_stop: 0.0001
    sinkhorn_iters: 1000
  per:
    enabled: true
    prob: 0.2
    alpha: 0.6
    epsilon: 1.0e-06
seed: 1
total_steps: 300000
num_envs: 1
train:
  log_every: 1
  checkpoint_every: 100000
  torch_threads: 0
  precision: fp32
