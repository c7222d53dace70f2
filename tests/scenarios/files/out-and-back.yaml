# Integration test: go_to_start ends near the start (integration_test.py return_to_start).
description: out 0.2 m/s 4 s, left 0.15 m/s 3 s, back to the start
start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}
duration_s: 25
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 0.5, vx_mps: 0.2}
  - {t_s: 4.5, vy_mps: 0.15}
  - {t_s: 7.5, action: go_to_start}
measure:
  return_to_start: {max_error_m: 0.3}
  stand_at_end: true
