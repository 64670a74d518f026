# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 6a2e3285e322ff8f2c2d449131878679b97dc6da
  dirty: false
  time: 2026-12-25T15:07:22+0000
