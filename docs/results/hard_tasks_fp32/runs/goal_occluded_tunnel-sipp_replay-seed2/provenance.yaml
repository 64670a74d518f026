# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 423efa268543fe04f4dc3f7eb9d38f6a8c049273
  dirty: false
  time: 2026-12-25T06:19:24+0000
