env:
  kind: atari
  name: Gravitar
agent:
  name: atari_rnd_sipp
seed: 0
total_steps: 250000
num_envs: 8
