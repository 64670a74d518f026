env:
  kind: arena
  name: goal_tunnel.yaml
agent:
  name: ppo
seed: 0
total_steps: 16000
num_envs: 8
