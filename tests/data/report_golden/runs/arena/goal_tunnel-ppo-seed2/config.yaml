env:
  kind: arena
  name: goal_tunnel
agent:
  name: ppo
seed: 2
total_steps: 16000
num_envs: 8
