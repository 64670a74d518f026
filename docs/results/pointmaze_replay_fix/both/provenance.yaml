# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 9df1087eb09fdde5f30df3e2ff81ef59470e2aeb
  dirty: false
  time: 2026-12-25T04:58:30+0000
