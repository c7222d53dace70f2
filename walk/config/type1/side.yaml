# Walk parameters optimized for 'side' (robot type 1) by
# ./run optimize side: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.2 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/side.yaml as it was then (the type-0 set). Fitness 0.6085 (objectives.py; generation 18, candidate 8).
# Top speed set by hand to 0.62 (from 0.6723): at 0.6723 the Table 2 run fell on
# 3 of seeds 1-5 with the blend; at 0.62, on none.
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-side median 0.6114999999999999 falls 0
# Shipped: generation 18 candidate 8 (fitness 0.6085), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.122626
  double_support_ratio: 0.02676
  stance_width_extra_m: -0.000745
  max_vy_mps: 0.62
  max_step_y_m: 0.431594
  min_step_y_m: 0.094727
  max_accel_y_mps2: 1.742668
preview:
  com_height_m: 0.277807
balance:
  kp_pitch: 0.445368
  kp_roll: 0.625045
swing:
  step_height_m: 0.04742
  inner_control_ratio: 0.370182
pose:
  torso_drop_m: 0.067676
  torso_pitch_rad: 0.019255
zmp:
  offset_x_m: 0.020023
  offset_inward_m: -0.003508
