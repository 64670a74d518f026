# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 36936be2bb1be998787b688134c5789e5f604c20
  dirty: false
  time: 2026-12-25T04:38:41+0000
