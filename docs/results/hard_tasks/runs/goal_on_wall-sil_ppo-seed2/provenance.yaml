# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T12:41:57+0000
- live_steps: 510976
  iteration: 499
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T15:04:42+0000
- live_steps: 510976
  iteration: 499
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T15:46:53+0000
