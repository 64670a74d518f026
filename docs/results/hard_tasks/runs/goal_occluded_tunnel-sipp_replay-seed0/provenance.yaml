# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T18:59:20+0000
- live_steps: 303752
  iteration: 409
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T21:11:34+0000
- live_steps: 303752
  iteration: 409
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T22:08:59+0000
- live_steps: 588867
  iteration: 806
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T00:31:53+0000
- live_steps: 659571
  iteration: 901
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T01:23:58+0000
- live_steps: 966403
  iteration: 1322
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T03:41:32+0000
