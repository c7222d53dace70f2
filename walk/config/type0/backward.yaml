# Walk parameters optimized for 'backward' (robot type 0) by
# ./run optimize backward: CMA-ES, 97 generations x 14 candidates x 3 seeds = 4074 episodes, 17.2 min wall on 3 Dask worker process(es) over the run.
# Base: walk/config/simserver-lite.yaml. Fitness 0.8717 (objectives.py; generation 87, candidate 12).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-backward median 0.82055 falls 0
# Shipped: generation 63 candidate 0 (fitness 0.8457), the fastest finalist with no fall there.
# Top speed derated until no run fell: planner.max_vx_back_mps 0.7645 -> 0.7089
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.160921
  double_support_ratio: 0.002949
  stance_width_extra_m: -0.003956
  max_vx_back_mps: 0.708871
  min_step_x_m: -0.123825
  max_accel_x_mps2: 1.454893
preview:
  com_height_m: 0.239178
balance:
  kp_pitch: 0.148245
  kp_roll: 0.074101
swing:
  step_height_m: 0.075871
  inner_control_ratio: 0.466512
pose:
  torso_drop_m: 0.046555
  torso_pitch_rad: 0.010449
zmp:
  offset_x_m: 0.012844
  offset_inward_m: -0.00331
