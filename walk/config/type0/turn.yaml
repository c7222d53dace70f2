# Walk parameters optimized for 'turn' (robot type 0) by
# ./run optimize turn: CMA-ES, 60 generations x 14 candidates x 3 seeds = 2520 episodes, 7.9 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/simserver-lite.yaml. Fitness 3.4507 (objectives.py; generation 27, candidate 3).
# Top speed set by hand to 205 deg/s (3.578 rad/s) from the re-measured 4.3225: over
# seeds 1-30 the Table 2 turn (33 s) fell in 10-15 % of the runs at 247.6 deg/s
# commanded (about 179 deg/s turned) and in none of 20 at 205 (about 171 deg/s).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-turn median 178.576 falls 0
# Top speed derated until no run fell: planner.max_omega_radps 4.4552 -> 4.3225
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.138023
  double_support_ratio: 0.052269
  stance_width_extra_m: -0.006295
  max_omega_radps: 3.578  # 205 deg/s; see the header
  max_step_turn_rad: 1.094874
  max_accel_omega_radps2: 8.433371
preview:
  com_height_m: 0.296598
balance:
  kp_pitch: 0.241696
  kp_roll: 0.405954
swing:
  step_height_m: 0.03027
  inner_control_ratio: 0.47636
pose:
  torso_drop_m: 0.053985
  torso_pitch_rad: -0.071858
zmp:
  offset_x_m: 0.013816
  offset_inward_m: 0.005203
