# Walk parameters optimized for 'backward' (robot type 1) by
# ./run optimize backward: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.3 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/backward.yaml as it was then (the type-0 set). Fitness 1.0069 (objectives.py; generation 15, candidate 3).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-backward median 0.9288000000000001 falls 0
# Shipped: generation 23 candidate 0 (fitness 0.9436), the fastest finalist with no fall there.
# Top speed derated until no run fell: planner.max_vx_back_mps 0.8584 -> 0.8328
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.17024
  double_support_ratio: 0.008616
  stance_width_extra_m: -0.007937
  max_vx_back_mps: 0.832812
  min_step_x_m: -0.177089
  max_accel_x_mps2: 0.899824
preview:
  com_height_m: 0.255291
balance:
  kp_pitch: 0.09808
  kp_roll: 0.072893
swing:
  step_height_m: 0.063639
  inner_control_ratio: 0.496081
pose:
  torso_drop_m: 0.03633
  torso_pitch_rad: -0.080843
zmp:
  offset_x_m: 0.011354
  offset_inward_m: -0.010608
