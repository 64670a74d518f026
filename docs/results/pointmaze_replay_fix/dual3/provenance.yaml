# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: d26626efb99b70d41e642184b07a1c49285ac86d
  dirty: false
  time: 2026-12-25T04:48:52+0000
