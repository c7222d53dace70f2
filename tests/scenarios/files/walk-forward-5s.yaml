# Integration test: 5 s forward at 0.3 m/s must cover at least 1 m without a fall.
description: forward 0.3 m/s for 5 s
start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}
duration_s: 7.5
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 0.5, vx_mps: 0.3}
  - {t_s: 5.5, action: stop}
measure:
  min_distance_m: 1.0
  stand_at_end: true
