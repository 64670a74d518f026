# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T19:06:27+0000
- live_steps: 200704
  iteration: 196
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T21:11:34+0000
- live_steps: 200704
  iteration: 196
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-23T22:09:00+0000
- live_steps: 399360
  iteration: 390
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T00:31:54+0000
- live_steps: 445440
  iteration: 435
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T01:24:02+0000
- live_steps: 653312
  iteration: 638
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T03:41:33+0000
- live_steps: 684032
  iteration: 668
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T03:58:23+0000
- live_steps: 686080
  iteration: 670
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T03:59:46+0000
- live_steps: 713728
  iteration: 697
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T04:38:28+0000
- live_steps: 897024
  iteration: 876
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T07:12:56+0000
- live_steps: 926720
  iteration: 905
  commit: 5c1bcb67e1ce8ffd1602119cb724b4a13f8a3d83
  dirty: false
  time: 2026-12-24T07:59:36+0000
