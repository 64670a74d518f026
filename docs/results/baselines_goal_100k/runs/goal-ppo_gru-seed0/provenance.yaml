# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 31a29592ed6989d0d1c9e7c1cf76a6e05d5492fd
  dirty: false
  time: 2026-12-22T01:46:28+0000
