env:
  kind: arena
  name: goal
agent:
  name: sipp_replay
  replay:
    enabled: true
    buffer_size: 10
    prob: 0.3
    draw: segment
    threshold: 0.0
    logp: current
seed: 2
total_steps: 12000
num_envs: 8
