# Walk parameters optimized for 'side' (robot type 3) by
# ./run optimize side: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.1 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/side.yaml as it was then (the type-0 set). Fitness 0.3706 (objectives.py; generation 19, candidate 7).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-side median 0.3155 falls 0
# Shipped: generation 22 candidate 9 (fitness 0.3507), the fastest finalist with no fall there.
# Top speed derated until no run fell: planner.max_vy_mps 0.5832 -> 0.5658
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.121405
  double_support_ratio: 0.026704
  stance_width_extra_m: -0.00015
  max_vy_mps: 0.565823
  max_step_y_m: 0.47966
  min_step_y_m: 0.072346
  max_accel_y_mps2: 2.432877
preview:
  com_height_m: 0.28164
balance:
  kp_pitch: 0.27679
  kp_roll: 0.634033
swing:
  step_height_m: 0.053816
  inner_control_ratio: 0.355581
pose:
  torso_drop_m: 0.077316
  torso_pitch_rad: -0.044765
zmp:
  offset_x_m: -0.006313
  offset_inward_m: 0.015832
