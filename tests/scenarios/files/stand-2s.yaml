# Integration test (fake server replaying a real capture): stand for 2 s.
description: stand still 2 s
start: {x_m: -5.0, y_m: 0.0, rot_deg: 0}
duration_s: 2
timeline:
  - {t_s: 0, action: stop}
