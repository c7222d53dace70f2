# Walk parameters for simserver-lite and the real rcssserver3d (same ODE physics),
# robot type 0. Only the keys that differ from walk-defaults.yaml (the paper's
# Table 1). The base of ./run optimize (optimize/README.md), and the single set
# the agent falls back to when no per-motion set (walk/config/type<N>/) is built in.
#
# Why each value:
# - swing.step_height_m 0.05: with the paper's 2 cm apex the swing foot scuffs
#   the ground above about 0.3 m/s (near mid-swing the swing knee and hip need
#   more than the 6.14 rad/s joint limit, lag, and the foot runs low), and the
#   robot trips. 5 cm leaves room for that lag.
# - planner.step_period_s 0.17 (paper 0.2): the same speed with shorter,
#   quicker steps keeps the lateral CoM sway smaller. Measured end to end:
#   0.2 s -> side 0.25 m/s, 0.17 s -> 0.28-0.29 m/s; 0.15 s loses forward speed
#   (0.39 m/s), 0.25-0.3 s fall walking forward at 0.5 m/s.
# - swing.inner_control_ratio 0.45 (1/3 before): the foot moves forward earlier
#   in the swing and its peak horizontal speed drops from 1.46x to about 1.31x
#   the mean, so it lands closer to its target: backward 0.48 -> 0.49 m/s.
# - balance.kp_pitch/kp_roll 0.2 (0.5 before): with the server's action latency
#   the 0.5 loop rocks the trunk (pitch RMS 3.3 deg, roll 2.6 deg walking
#   forward); 0.2 halves both (1.4 / 0.65 deg) and walks slightly faster.
# - preview.com_height_m 0.23 (paper 0.21): nearer the real whole-body CoM
#   height of this crouch (0.247 m); side 0.286 -> 0.288 m/s.
# - engine.heading_gain_per_s 2: heading hold on the measured trunk yaw. On ODE
#   the feet slip about 1 deg/s of yaw walking straight (24 deg over the 20 s
#   forward run) and turning in place loses 13 % of the turn; with the hold,
#   turn 60 -> 60.5 deg/s. Needs the agent to pass MeasuredState::trunk_yaw_rad
#   and yaw_valid (without them it does nothing).
# - engine.kinematic_odometry true: the odometry (used by go_to_start) follows
#   the torso through the measured legs from the sole in contact, so steps that
#   land short do not accumulate: paper-scenario-1 ends 0.05-0.15 m from its
#   start instead of 0.4-5 m (with the yaw from the agent; without it 3-5 m).
#
# Measured end to end (rc3d-agent over TCP, simserver-lite sync mode, ground
# truth, vision noise on, seeds 1-5; walk/README.md has the table and command).
engine:
  heading_gain_per_s: 2
  kinematic_odometry: true
planner:
  step_period_s: 0.17
preview:
  com_height_m: 0.23
balance:
  kp_pitch: 0.2
  kp_roll: 0.2
swing:
  step_height_m: 0.05
  inner_control_ratio: 0.45
