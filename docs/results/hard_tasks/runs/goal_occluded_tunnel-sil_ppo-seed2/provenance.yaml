# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T17:12:19+0000
- live_steps: 219136
  iteration: 214
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T17:42:56+0000
