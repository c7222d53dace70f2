# The slow-speed set of robot type 4: a copy of its forward set (no slow-speed set
# has been tuned for this type; the type-0 tuned set, walk/config/simserver-lite.yaml,
# made the start of every sprint fall on type 3: the blend starts from the base set).
# Walk parameters optimized for 'forward' (robot type 4) by
# ./run optimize forward: CMA-ES, 25 generations x 12 candidates x 3 seeds = 900 episodes, 4.2 min wall on 2 Dask worker process(es) over the run.
# Base: walk/config/type0/forward.yaml as it was then (the type-0 set). Fitness 0.8247 (objectives.py; generation 23, candidate 5).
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
# Re-measured by the Table 2 protocol on unseen seeds [101, 102, 103, 104, 105, 106, 107, 108, 109, 110]: table2-forward median 0.8178 falls 0
# Shipped: generation 23 candidate 5 (fitness 0.8247), the fastest finalist with no fall there.
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.159723
  double_support_ratio: 0.011636
  stance_width_extra_m: 0.000188
  max_vx_mps: 0.901505
  max_step_x_m: 0.14281
  max_accel_x_mps2: 0.888516
preview:
  com_height_m: 0.249312
balance:
  kp_pitch: 0.034531
  kp_roll: 0.121781
swing:
  step_height_m: 0.071426
  inner_control_ratio: 0.364998
pose:
  torso_drop_m: 0.052139
  torso_pitch_rad: 0.030155
zmp:
  offset_x_m: -0.004958
  offset_inward_m: -0.005614
