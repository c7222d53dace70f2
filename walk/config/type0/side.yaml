# Walk parameters optimized for 'side' (robot type 0) by
# ./run optimize side: CMA-ES, 60 generations x 14 candidates x 3 seeds = 2520 episodes, 7.1 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/simserver-lite.yaml. Fitness 0.5441 (objectives.py; generation 55, candidate 4).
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
#   planner.max_vy_mps: [0.25, 0.9]
#   planner.max_step_y_m: [0.15, 0.5]
#   planner.min_step_y_m: [0.05, 0.14]
#   planner.max_accel_y_mps2: [0.5, 4]
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-side median 0.5458000000000001 falls 0
# Shipped: generation 55 candidate 3 (fitness 0.5414), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.139359
  double_support_ratio: 0.060756
  stance_width_extra_m: -0.005211
  max_vy_mps: 0.586602
  max_step_y_m: 0.454967
  min_step_y_m: 0.066711
  max_accel_y_mps2: 2.365907
preview:
  com_height_m: 0.265015
balance:
  kp_pitch: 0.334144
  kp_roll: 0.50702
swing:
  step_height_m: 0.048763
  inner_control_ratio: 0.35341
pose:
  torso_drop_m: 0.064038
  torso_pitch_rad: 0.078452
zmp:
  offset_x_m: 0.008344
  offset_inward_m: -0.002774
