# Table 2 the paper's way: 10 full turns in place, timed.
# The command is the top speed of the per-motion set (walk/config/type0/),
# the fastest ./run optimize found with no fall on ten seeds it never trained on
# (Table 2 reports each team's top speed). Measured: see README.md.
description: "Table 2: turn in place, commanded 205 deg/s (bar 60), 10 full turns timed"
start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}
duration_s: 37
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, omega_dps: 205}
  - {t_s: 34, action: stop}
measure:
  turn: {turns: 10, from_s: 2}
  stand_at_end: true
