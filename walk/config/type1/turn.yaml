# Walk parameters optimized for 'turn' (robot type 1) by
# ./run optimize turn: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 2.6 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/turn.yaml as it was then (the type-0 set). Fitness 3.2123 (objectives.py; generation 12, candidate 7).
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
#   planner.max_omega_radps: [1.5, 4.5]
#   planner.max_step_turn_rad: [0.4, 1.5]
#   planner.max_accel_omega_radps2: [2, 30]
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-turn median 185.185 falls 0
# Shipped: generation 12 candidate 7 (fitness 3.2123), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.120649
  double_support_ratio: 0.000137
  stance_width_extra_m: -0.00036
  max_omega_radps: 4.098134
  max_step_turn_rad: 0.984601
  max_accel_omega_radps2: 12.051633
preview:
  com_height_m: 0.292782
balance:
  kp_pitch: 0.369592
  kp_roll: 0.173474
swing:
  step_height_m: 0.025425
  inner_control_ratio: 0.472974
pose:
  torso_drop_m: 0.055458
  torso_pitch_rad: 0.041927
zmp:
  offset_x_m: 0.019349
  offset_inward_m: -0.003366
