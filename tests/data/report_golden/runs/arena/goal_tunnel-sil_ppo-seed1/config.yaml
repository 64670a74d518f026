env:
  kind: arena
  name: goal_tunnel.yaml
agent:
  name: sil_ppo
seed: 1
total_steps: 16000
num_envs: 8
