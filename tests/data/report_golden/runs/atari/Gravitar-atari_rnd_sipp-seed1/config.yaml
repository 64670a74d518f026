env:
  kind: atari
  name: ALE/Gravitar-v5
agent:
  name: atari_rnd_sipp
seed: 1
total_steps: 250000
num_envs: 8
