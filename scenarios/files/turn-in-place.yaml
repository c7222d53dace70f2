description: turn in place counter-clockwise at 60 deg/s, two full turns timed
start: {x_m: -8.0, y_m: 0.0, rot_deg: 0}
duration_s: 16
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, omega_dps: 60}
  - {t_s: 14, action: stop}
measure:
  turn: {turns: 2, from_s: 1.5}
  stand_at_end: true
