# Resolved configs of every shipped preset, first written by the code before issue 16's typed config;
# tests/test_config.py checks that resolve_config still gives exactly these (and rewrites them when run).
atari_rnd arena goal:
  env:
    kind: arena
    name: goal
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp arena goal:
  env:
    kind: arena
    name: goal
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
atari_rnd_sipp gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: atari_rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 1.0
      memory: none
    replay:
      enabled: true
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 500000000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
per_ppo_mlp arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp atari Gravitar:
  env:
    kind: atari
    name: Gravitar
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp atari Pong:
  env:
    kind: atari
    name: Pong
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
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
  seed: 0
  total_steps: 300000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
per_ppo_mlp gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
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
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_d gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo_d
    ppo:
      n_steps: 1000
      gamma: 0.998
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 6
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: zero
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_gru gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: ppo_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
ppo_mlp arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo_mlp gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 1
  agent:
    name: ppo_mlp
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
rnd arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: rnd
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
rnd_sipp gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 1.0
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: sil_ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sil_ppo_mlp arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sil_ppo_mlp gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 1
  agent:
    name: sil_ppo_mlp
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
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_match gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 1
  agent:
    name: sipp_match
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
      enabled: true
      prob: 0.2
      embedding: raw
      cost: cosine
      weighting: softmax
      temperature: 0.1
      sinkhorn_reg: 0.05
      sinkhorn_stop: 0.0001
      sinkhorn_iters: 1000
    per:
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: sipp_replay
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 4
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_gru gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 4
  agent:
    name: sipp_replay_gru
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: gru
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 2000000
  num_envs: 8
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
sipp_replay_mlp arena goal:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp arena goal_tunnel:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp arena my/goal_behind_wall.yaml:
  env:
    kind: arena
    name: my/goal_behind_wall.yaml
    decision_period: 3
    frame_skip: 2
    max_steps: 1000
    reward: binary
    quality: fast
    frame_stack: 1
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp atari Gravitar:
  env:
    kind: atari
    name: Gravitar
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp atari Pong:
  env:
    kind: atari
    name: Pong
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp gym Hopper-v4:
  env:
    kind: gym
    name: Hopper-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp gym InvertedPendulum-v4:
  env:
    kind: gym
    name: InvertedPendulum-v4
    kwargs: {}
    frame_stack: 1
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 300000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
sipp_replay_mlp gym PointMaze_Medium_Diverse_G-v3:
  env:
    kind: gym
    name: PointMaze_Medium_Diverse_G-v3
    kwargs: {}
    frame_stack: 1
  agent:
    name: sipp_replay_mlp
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
      dual_clip: 3.0
      value_clip: null
      vf_coef: 1.0
      ent_coef: 0.0
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.1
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 0
  total_steps: 1000000
  num_envs: 1
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
ppo arena goal seed=3 steps=1000 num_envs=2 ppo.lr=3e-4 replay.prob=0.9 env.max_steps=50 train.precision=fp32:
  env:
    kind: arena
    name: goal
    decision_period: 3
    frame_skip: 2
    max_steps: 50
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: ppo
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0003
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: 0.15
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: false
      buffer_size: 10
      prob: 0.9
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 3
  total_steps: 1000
  num_envs: 2
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: fp32
rnd_sipp arena goal_tunnel seed=1 steps=None num_envs=4 rnd.int_coef=0.5 ppo.value_clip=null env.max_steps=null:
  env:
    kind: arena
    name: goal_tunnel
    decision_period: 3
    frame_skip: 2
    max_steps: null
    reward: binary
    quality: fast
    frame_stack: 4
  agent:
    name: rnd_sipp
    ppo:
      n_steps: 128
      gamma: 0.99
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: false
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 7
      clip: 0.15
      dual_clip: null
      value_clip: null
      vf_coef: 0.1
      ent_coef: 0.02
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: null
      memory: none
    replay:
      enabled: true
      buffer_size: 10
      prob: 0.3
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
      gamma_int: 0.99
      ext_coef: 2.0
      int_coef: 0.5
      update_proportion: 1.0
      init_steps: 1000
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 1
  total_steps: 1000000
  num_envs: 4
  train:
    log_every: 1
    checkpoint_every: 100000
    torch_threads: 0
    precision: auto
atari_rnd atari Pong seed=2 steps=5000 num_envs=None ppo.reward_clip=2 replay.draw=episode:
  env:
    kind: atari
    name: Pong
  agent:
    name: atari_rnd
    ppo:
      n_steps: 128
      gamma: 0.999
      gae_lambda: 0.95
      lr: 0.0001
      anneal_lr: true
      adam_eps: 1.0e-05
      epochs: 4
      minibatches: 4
      clip: 0.1
      dual_clip: null
      value_clip: 0.1
      vf_coef: 0.5
      ent_coef: 0.001
      max_grad_norm: 0.5
      norm_adv: true
      reward_clip: 2.0
      memory: none
    replay:
      enabled: false
      buffer_size: 1
      prob: 0.1
      draw: episode
      ties: newest
      threshold: 0.0
      logp: current
      action: sampled
      seed_episodes: null
    rnd:
      enabled: true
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
      enabled: false
      prob: 0.2
      alpha: 0.6
      epsilon: 1.0e-06
  seed: 2
  total_steps: 5000
  num_envs: 128
  train:
    log_every: 1
    checkpoint_every: 1000000
    torch_threads: 0
    precision: auto
