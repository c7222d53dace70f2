# Table 2 the paper's way: walk 20 s, record the position every cycle, speed =
# distance over the 20 s window (the first second after the command is skipped).
# The command is the top speed of the per-motion set (walk/config/type0/),
# the fastest ./run optimize found with no fall on ten seeds it never trained on
# (Table 2 reports each team's top speed). Measured: see README.md.
description: "Table 2: side walk (left), commanded 0.586 m/s (Table 1 bar 0.3), 20 s from recorded positions"
start: {x_m: -8.0, y_m: -8.0, rot_deg: 0}
duration_s: 24
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0, vy_mps: 0.586}
  - {t_s: 22, action: stop}
measure:
  speed: {from_s: 2, to_s: 22}
  stand_at_end: true
