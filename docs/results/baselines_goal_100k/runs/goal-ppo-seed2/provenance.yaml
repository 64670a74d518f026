# Which code trained this run: an entry per start and resume (report reads it)
starts:
- live_steps: 0
  iteration: 0
  commit: 45224fc88a02ecd07fca9dbfaa1a670413d75b38
  dirty: false
  time: 2026-12-22T04:13:03+0000
- live_steps: 220160
  iteration: 215
  commit: 45224fc88a02ecd07fca9dbfaa1a670413d75b38
  dirty: false
  time: 2026-12-22T05:52:42+0000
