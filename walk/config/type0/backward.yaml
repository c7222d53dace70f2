# Walk parameters optimized for 'backward' (robot type 0) by
# ./run optimize backward: CMA-ES, 30 generations x 12 candidates x 4 seeds = 1440 episodes, 9.5 min wall on 2 Dask worker process(es) over the run.
# Base: the winner of a first run (8 s episodes, 3 seeds, 97 generations), whose
# Table 2 runs fell in about one in ten; this second run used 16 s episodes and 4 seeds. Fitness 0.8176 (objectives.py; generation 29, candidate 11).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-backward median 0.8255 falls 0
# Shipped: generation 29 candidate 11 (fitness 0.8176), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.160905
  double_support_ratio: 0.029732
  stance_width_extra_m: -0.006569
  max_vx_back_mps: 0.688338
  min_step_x_m: -0.131031
  max_accel_x_mps2: 0.990986
preview:
  com_height_m: 0.24623
balance:
  kp_pitch: 0.237937
  kp_roll: 0.153037
swing:
  step_height_m: 0.069272
  inner_control_ratio: 0.477189
pose:
  torso_drop_m: 0.043917
  torso_pitch_rad: -0.03345
zmp:
  offset_x_m: 0.014814
  offset_inward_m: 0.007193
