# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T03:59:45+0000
- live_steps: 57344
  iteration: 56
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T04:38:27+0000
- live_steps: 422912
  iteration: 413
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T07:12:53+0000
- live_steps: 477184
  iteration: 466
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T07:59:34+0000
- live_steps: 623616
  iteration: 609
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T08:49:32+0000
- live_steps: 822272
  iteration: 803
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T10:15:23+0000
- live_steps: 912384
  iteration: 891
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T11:21:20+0000
