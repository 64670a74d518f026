env:
  kind: atari
  name: Venture
agent:
  name: atari_rnd
seed: 0
total_steps: 250000
num_envs: 8
