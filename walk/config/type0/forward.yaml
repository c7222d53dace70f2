# Walk parameters optimized for 'forward' (robot type 0) by
# ./run optimize forward: CMA-ES, 80 generations x 14 candidates x 3 seeds = 3360 episodes, 13.3 min wall on 4 Dask worker process(es) over the run.
# Base: walk/config/simserver-lite.yaml. Fitness 0.7991 (objectives.py; generation 57, candidate 1).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-forward median 0.8013 falls 0
# Shipped: generation 31 candidate 13 (fitness 0.7962), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.129034
  double_support_ratio: 0.008155
  stance_width_extra_m: -0.002265
  max_vx_mps: 0.958755
  max_step_x_m: 0.165831
  max_accel_x_mps2: 1.877515
preview:
  com_height_m: 0.253604
balance:
  kp_pitch: 0.324493
  kp_roll: 0.249674
swing:
  step_height_m: 0.069329
  inner_control_ratio: 0.401318
pose:
  torso_drop_m: 0.06379
  torso_pitch_rad: 0.038505
zmp:
  offset_x_m: -0.004728
  offset_inward_m: -0.000987
