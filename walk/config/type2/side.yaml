# Walk parameters optimized for 'side' (robot type 2) by
# ./run optimize side: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.0 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/side.yaml as it was then (the type-0 set). Fitness 0.5043 (objectives.py; generation 22, candidate 4).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-side median 0.51235 falls 0
# Shipped: generation 21 candidate 9 (fitness 0.5041), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.132729
  double_support_ratio: 0.005458
  stance_width_extra_m: -0.003385
  max_vy_mps: 0.579743
  max_step_y_m: 0.466883
  min_step_y_m: 0.082404
  max_accel_y_mps2: 2.099507
preview:
  com_height_m: 0.305698
balance:
  kp_pitch: 0.29138
  kp_roll: 0.180705
swing:
  step_height_m: 0.039631
  inner_control_ratio: 0.425305
pose:
  torso_drop_m: 0.073955
  torso_pitch_rad: 0.116103
zmp:
  offset_x_m: 0.01948
  offset_inward_m: -0.004787
