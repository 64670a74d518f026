starts:
- commit: 0123456789abcdef0123456789abcdef01234567
  dirty: false
