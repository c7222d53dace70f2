# Walk straight ahead at the paper's Table 1 forward speed.
description: forward walk, 0.5 m/s for 10 s
start: {x_m: -10.0, y_m: 0.0, rot_deg: 0}
duration_s: 13
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.5}
  - {t_s: 11, action: stop}
measure:
  speed: {from_s: 2, to_s: 11}
  stand_at_end: true
