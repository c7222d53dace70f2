description: diagonal walk at 45 degrees (forward-left), 0.3 m/s on each axis for 10 s
start: {x_m: -10.0, y_m: -4.0, rot_deg: 0}
duration_s: 13
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.3, vy_mps: 0.3}
  - {t_s: 11, action: stop}
measure:
  speed: {from_s: 2, to_s: 11}
  stand_at_end: true
