# Walk parameters for the ODE stand-in (simserver-lite), robot types 0, 1, 3, 4.
# Only the keys that differ from walk-defaults.yaml (the paper's Table 1).
#
# Why: with the paper's 2 cm swing apex the swing foot scuffs the ground above
# about 0.3 m/s (the knee and hip of the swing leg need more than the server's
# 6.14 rad/s joint speed near mid-swing, so they lag and the foot runs low) and
# the robot trips. A 5 cm apex leaves room for that lag.
#
# Measured on the stand-in's ODE world in-process (one-cycle action latency,
# trunk tilt from ground truth), 8 s per command, speed over its last 6 s in the
# robot frame, no falls, type 0: forward 0.5 -> 0.48 m/s, backward 0.5 -> 0.47-0.49,
# side 0.3 -> 0.25-0.27, turn 60 -> 51-54 deg/s; turn 125 -> 108-118 deg/s,
# backward 0.59 -> 0.54. Type 2 (slow ankle roll) still falls walking forward
# at 0.5 m/s with these values.
swing:
  step_height_m: 0.05
