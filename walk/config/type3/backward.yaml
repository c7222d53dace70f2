# Walk parameters optimized for 'backward' (robot type 3) by
# ./run optimize backward: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.5 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/backward.yaml as it was then (the type-0 set). Fitness 0.9585 (objectives.py; generation 17, candidate 10).
# Searched keys and their ranges:
#   planner.step_period_s: [0.12, 0.3]
#   planner.double_support_ratio: [0, 0.4]
#   planner.stance_width_extra_m: [-0.01, 0.05]
#   swing.step_height_m: [0.02, 0.09]
#   swing.inner_control_ratio: [0.15, 0.5]
#   preview.com_height_m: [0.17, 0.32]
#   pose.torso_drop_m: [0.03, 0.09]
#   pose.torso_pitch_rad: [-0.1, 0.3]
#   zmp.offset_x_m: [-0.03, 0.03]
#   zmp.offset_inward_m: [-0.02, 0.02]
#   balance.kp_pitch: [0, 1]
#   balance.kp_roll: [0, 1]
#   planner.max_vx_back_mps: [0.4, 1.1]
#   planner.min_step_x_m: [-0.3, -0.06]
#   planner.max_accel_x_mps2: [0.5, 4]
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-backward median 0.9478 falls 0
# Shipped: generation 17 candidate 10 (fitness 0.9585), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.160218
  double_support_ratio: 0.035748
  stance_width_extra_m: -0.008697
  max_vx_back_mps: 0.924244
  min_step_x_m: -0.154305
  max_accel_x_mps2: 1.349535
preview:
  com_height_m: 0.288338
balance:
  kp_pitch: 0.139631
  kp_roll: 0.364241
swing:
  step_height_m: 0.070378
  inner_control_ratio: 0.417209
pose:
  torso_drop_m: 0.052827
  torso_pitch_rad: -0.009613
zmp:
  offset_x_m: 0.003993
  offset_inward_m: 0.007966
