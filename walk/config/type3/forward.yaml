# Walk parameters optimized for 'forward' (robot type 3) by
# ./run optimize forward: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.6 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/forward.yaml as it was then (the type-0 set). Fitness 0.8731 (objectives.py; generation 23, candidate 9).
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
#   planner.max_vx_mps: [0.4, 1.2]
#   planner.max_step_x_m: [0.08, 0.3]
#   planner.max_accel_x_mps2: [0.5, 4]
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-forward median 0.868 falls 0
# Shipped: generation 23 candidate 9 (fitness 0.8731), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.139194
  double_support_ratio: 0.012473
  stance_width_extra_m: -0.004634
  max_vx_mps: 1.02387
  max_step_x_m: 0.149138
  max_accel_x_mps2: 1.629028
preview:
  com_height_m: 0.285361
balance:
  kp_pitch: 0.102809
  kp_roll: 0.024998
swing:
  step_height_m: 0.073204
  inner_control_ratio: 0.29232
pose:
  torso_drop_m: 0.0802
  torso_pitch_rad: 0.16213
zmp:
  offset_x_m: 0.001899
  offset_inward_m: 0.015212
