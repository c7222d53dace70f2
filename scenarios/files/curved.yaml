# The paper (Shafii et al.), §3, Fig. 8: 0.2 m/s while turning 6 deg per 0.2 s step (30 deg/s).
description: curved walk, 0.2 m/s forward with 30 deg/s (Fig. 8)
start: {x_m: -8.0, y_m: -2.0, rot_deg: 0}
duration_s: 15
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.2, omega_dps: 30}
  - {t_s: 13, action: stop}
measure:
  stand_at_end: true
