# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T08:49:32+0000
- live_steps: 182641
  iteration: 242
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T10:15:23+0000
- live_steps: 252454
  iteration: 342
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T11:21:20+0000
- live_steps: 308072
  iteration: 419
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T11:55:13+0000
- live_steps: 565132
  iteration: 775
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T14:46:18+0000
