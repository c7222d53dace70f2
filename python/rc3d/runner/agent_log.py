"""The agent's per-cycle log (rc3d-agent --log, rc3d-episode's agent.csv), as the
Python side reads it: by its header names, never by position. AGENT_COLUMNS is every
column the package reads; the agent writes more, in an order that is its own."""

from rc3d.runner.csvio import read_csv, read_header
from rc3d.runner.errors import RunnerError

# The walk command of the cycle (the scenario's, clamped by the walk).
CMD_VX = "cmd_vx_mps"
CMD_VY = "cmd_vy_mps"
CMD_OMEGA = "cmd_omega_radps"

AGENT_COLUMNS = (
    "server_time_s", "t_s",                      # server clock; scenario time since PlayOn
    "roll_rad", "pitch_rad", "yaw_rad",          # trunk attitude estimate, gyro heading
    CMD_VX, CMD_VY, CMD_OMEGA,
    "fall_state", "motion",                      # 0 upright .. 2 fallen; walk, get_up_*, ...
    "est_x_m", "est_y_m", "est_yaw_rad",         # the pose the agent acts on (field)
    "odo_x_m", "odo_y_m", "odo_yaw_rad",         # its walk odometry alone
    "com_x_m", "com_y_m",                        # the walk's CoM, ZMP reference and ZMP
    "zmp_ref_x_m", "zmp_ref_y_m", "zmp_x_m", "zmp_y_m",  # (walk frame)
)


def missing_columns(header):
    """The AGENT_COLUMNS a header lacks, in AGENT_COLUMNS order."""
    have = set(header)
    return [c for c in AGENT_COLUMNS if c not in have]


def read_agent_log(path):
    """The log's rows as dicts by column name ([] when it is missing or empty);
    RunnerError when its header lacks a column the measurements read."""
    header = read_header(path)
    missing = missing_columns(header) if header else []
    if missing:
        raise RunnerError(f"{path}: the agent log has no column {', '.join(missing)}")
    return read_csv(path)


def has_walk_command(row):
    """Does the row's cycle carry a walk command (any of vx, vy, omega non-zero)?"""
    return abs(row[CMD_VX]) + abs(row[CMD_VY]) + abs(row[CMD_OMEGA]) > 0
