# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5a33eac9acb04741904758d8911491d3b60d75a5
  dirty: false
  time: 2026-12-25T00:33:10+0000
