# Deliberately invalid (integration test of the error message): a speed in cm/s.
duration_s: 5
timeline:
  - {t_s: 0, action: stop}
  - {t_s: 1, vx_mps: 30}
