# rc3d walk engine parameters: the defaults (rc3d/walk/walk_params.hpp), written by
# `rc3d-walk-csv --dump-params`. Every key is optional; comments give unit,
# allowed range and meaning. The paper's Table 1 values where it gives one.
engine:
  robot_type: 0  # 1, [0, 4]: nao_hetero robot type
  max_dt_s: 0.1  # s, [0.005, 1]: longer update intervals are clamped
  init_blend_s: 0.6  # s, [0, 5]: after reset: measured pose to stand
  heading_gain_per_s: 0  # 1/s, [0, 20]: heading hold on the measured yaw
  heading_max_radps: 0.5  # rad/s, [0, 3]: cap of the heading-hold turn rate
  kinematic_odometry: false  # odometry from the measured legs
planner:
  step_period_s: 0.2  # s, [0.05, 1]: one step: double + single support
  double_support_ratio: 0.15  # 1, [0, 0.6]: double-support share of a step
  start_delay_s: 0.2  # s, [0, 2]: first walk vector to first weight shift
  start_shift_s: 0.2  # s, [0, 2]: double support of the first step
  commit_lead_s: 0.3  # s, [0, 1]: steps starting this soon are not re-planned
  stop_shift_s: 0.2  # s, [0.02, 2]: ZMP back to the midpoint when stopping
  stance_width_extra_m: 0  # m, [-0.02, 0.1]: added to the model hip offset
  min_step_x_m: -0.12  # m, [-0.3, 0]: A: most backward step, support frame
  max_step_x_m: 0.15  # m, [0, 0.3]: B: most forward step, support frame
  min_step_y_m: 0.09  # m, [0, 0.4]: C: least sole spacing, support frame
  max_step_y_m: 0.3  # m, [0.05, 0.5]: D: most sole spacing, support frame
  max_step_turn_rad: 0.9  # rad, [0, 1.5]: toes-out turn of one step
  max_step_turn_in_rad: 0  # rad, [0, 0.3]: toes-in turn of one step
  min_y_per_turn_m_per_rad: 0.03  # m/rad, [0, 0.3]: C grows with the turn
  max_vx_mps: 0.8  # m/s, [0, 3]: walk vector clamp, forward
  max_vx_back_mps: 0.7  # m/s, [0, 3]: walk vector clamp, backward
  max_vy_mps: 0.5  # m/s, [0, 3]: walk vector clamp, sideways
  max_omega_radps: 2.5  # rad/s, [0, 10]: walk vector clamp, turn
  max_accel_x_mps2: 1.5  # m/s^2, [0.01, 50]: walk vector rate limit, x
  max_accel_y_mps2: 1.5  # m/s^2, [0.01, 50]: walk vector rate limit, y
  max_accel_omega_radps2: 6  # rad/s^2, [0.01, 200]: walk vector rate limit, turn
zmp:
  offset_x_m: 0  # m, [-0.06, 0.06]: ZMP ahead of sole centre
  offset_inward_m: 0  # m, [-0.03, 0.03]: ZMP towards the other foot
preview:
  dt_s: 0.002  # s, [0.0005, 0.02]: preview sample period
  com_height_m: 0.21  # m, [0.05, 1]: cart-table height z_h
  gravity_mps2: 9.81  # m/s^2, [1, 20]: gravity
  horizon_s: 1  # s, [0.1, 4]: preview horizon
  q_e: 1  # 1, [1e-09, 1e+09]: ZMP error weight Q_e
  q_x: 0  # 1, [0, 1e+09]: state increment weight Q_x
  r: 1e-06  # 1, [1e-12, 1]: input weight R
swing:
  step_height_m: 0.02  # m, [0, 0.12]: swing apex height
  inner_control_ratio: 0.3333333333333333  # 1, [0, 0.5]: horizontal Bezier shape
balance:
  enabled: true  # use the trunk tilt
  kp_pitch: 0.5  # 1, [0, 2]: pitch P gain
  ki_pitch: 0  # 1/s, [0, 50]: pitch I gain
  kd_pitch: 0  # s, [0, 1]: pitch D gain
  kp_roll: 0.5  # 1, [0, 2]: roll P gain
  ki_roll: 0  # 1/s, [0, 50]: roll I gain
  kd_roll: 0  # s, [0, 1]: roll D gain
  integral_limit_rad_s: 0.1  # rad*s, [0, 1]: integral cap
  output_limit_rad: 0.15  # rad, [0, 0.5]: correction cap
pose:
  torso_drop_m: 0.055  # m, [0, 0.12]: crouch below standing
  torso_pitch_rad: 0  # rad, [-0.3, 0.4]: torso lean
  shoulder_pitch_rad: -1.5708  # rad, [-2, 2]: arm pitch (-pi/2 down)
  shoulder_out_rad: 0.15  # rad, [0, 1.6]: arm outward
  elbow_yaw_rad: 0  # rad, [-2, 2]: arm twist
  elbow_flex_rad: 0.3  # rad, [0, 1.55]: elbow bend
  head_pitch_rad: 0  # rad, [-0.78, 0.78]: head pitch
  com_iterations: 2  # 1, [1, 10]: CoM placement passes
joint_control:
  position_gain: 1  # 1, [0, 1]: error share per cycle
  limit_margin_rad: 0.01  # rad, [0, 0.1]: distance kept from joint limits
  speed_fraction: 1  # 1, [0.05, 1]: max speed share
  latency_cycles: 1  # 1, [0, 4]: server action latency
