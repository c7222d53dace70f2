description: induced falls to the front every 10 s while walking at 0.2 m/s; the robot gets up and walks on (./run experiment get-up)
duration_s: 62
start: {x_m: -12.0, y_m: 0.0, rot_deg: 0}
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 0.2}
  - {t_s: 3, action: fall, direction: front, vx_mps: 0.2}
  - {t_s: 13, action: fall, direction: front, vx_mps: 0.2}
  - {t_s: 23, action: fall, direction: front, vx_mps: 0.2}
  - {t_s: 33, action: fall, direction: front, vx_mps: 0.2}
  - {t_s: 43, action: fall, direction: front, vx_mps: 0.2}
  - {t_s: 53, action: fall, direction: front, vx_mps: 0.2}
