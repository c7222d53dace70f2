# Integration test: a stop command returns to a stable stand.
description: forward 0.3 m/s for 3 s, then stop and stand 3 s
start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}
duration_s: 7
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 0.5, vx_mps: 0.3}
  - {t_s: 3.5, action: stop}
measure:
  stand_at_end: true
