# Table 2 the paper's way: 10 full turns in place, timed.
description: "Table 2: turn in place at 60 deg/s (Table 1 bar), 10 full turns timed"
start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}
duration_s: 75
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, omega_dps: 60}
  - {t_s: 72, action: stop}
measure:
  turn: {turns: 10, from_s: 2}
  stand_at_end: true
