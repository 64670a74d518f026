env:
  kind: arena
  name: goal
agent:
  name: ppo
seed: 2
total_steps: 12000
num_envs: 8
