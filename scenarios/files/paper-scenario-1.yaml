# The paper (Shafii et al.), §3, Fig. 7: forward, side, diagonal back, then stop at the start.
# The text's "0.3 cm/s" side speed is read as 0.3 m/s (Table 1).
description: the paper's scenario 1 - forward 0.5 m/s 10 s, side 0.3 m/s 10 s, diagonal back (-0.5, -0.3) m/s 10 s, back to the start point and stop
start: {x_m: -10.0, y_m: -3.0, rot_deg: 0}
duration_s: 45
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.5}
  - {t_s: 11, vy_mps: 0.3}
  - {t_s: 21, vx_mps: -0.5, vy_mps: -0.3}
  - {t_s: 31, action: go_to_start}
measure:
  return_to_start: {max_error_m: 0.3}
  stand_at_end: true
