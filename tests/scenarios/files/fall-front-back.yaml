# Scenario test (get_up_episode_test): a fall to the front, then one to the back,
# each followed by the get-up and walking on at 0.2 m/s.
description: induced falls front then back while walking at 0.2 m/s; get up and walk on
start: {x_m: -10.0, y_m: 0.0, rot_deg: 0}
duration_s: 20
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 0.5, vx_mps: 0.2}
  - {t_s: 2, action: fall, direction: front, vx_mps: 0.2}
  - {t_s: 11, action: fall, direction: back, vx_mps: 0.2}
