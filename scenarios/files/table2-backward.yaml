# Table 2 the paper's way: walk 20 s, record the position every cycle, speed =
# distance over the 20 s window (the first second after the command is skipped).
# The command is the top speed of the per-motion set (walk/config/type0/),
# the fastest ./run optimize found with no fall on ten seeds it never trained on
# (Table 2 reports each team's top speed). Measured: see README.md.
description: "Table 2: backward walk, commanded -0.688 m/s (Table 1 bar 0.5), 20 s from recorded positions"
# Facing the own goal line 1 m behind it, so the backward walk crosses the field:
# at 0.8 m/s the 23 s of walking cover 18 m, more than the 14 m from x = -1 to
# the own goal, which the robot met and fell over from the earlier start.
start: {x_m: -14.0, y_m: 0.0, rot_deg: 180}
duration_s: 24
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: -0.688, vy_mps: 0}
  - {t_s: 22, action: stop}
measure:
  speed: {from_s: 2, to_s: 22}
  stand_at_end: true
