"""The agent's own pose against the truth, cycle by cycle: how far its estimate (the
pose it acts on) and its walk odometry alone were from where the robot was."""

import math

from rc3d.runner.agent_log import has_walk_command
from rc3d.runner.falls import FALL_TORSO_Z_M
from rc3d.runner.geometry import rms, wrap_angle

CYCLE_S = 0.02  # both clocks tick in 20 ms cycles
POSE_KEYS = ("est_x_m", "est_y_m", "est_yaw_rad", "odo_x_m", "odo_y_m", "odo_yaw_rad", "yaw_rad")
CLOCK_SHIFTS_S = tuple(k * 0.005 for k in range(-12, 13))  # +-0.06 s in quarter cycles


def cycle_of(t_s):
    """A time as a whole number of cycles."""
    return int(round(t_s / CYCLE_S))


def agent_at(by_cycle, t_s):
    """The agent's row at time t_s, from rows keyed by cycle_of: a row of its own at a
    whole cycle; between two cycles the pose keys (POSE_KEYS, headings along the
    short way) linearly interpolated, the rest from the earlier row. None outside."""
    x = t_s / CYCLE_S
    k = math.floor(x + 1e-6)
    frac = x - k
    a = by_cycle.get(k)
    if a is None or frac < 1e-6:
        return a
    b = by_cycle.get(k + 1)
    if b is None:
        return None
    row = dict(a)
    for key in POSE_KEYS:
        va, vb = a.get(key), b.get(key)
        if isinstance(va, float) and isinstance(vb, float):
            d = wrap_angle(vb - va) if key.endswith("yaw_rad") else vb - va
            row[key] = va + frac * d
    return row


def clock_shift_s(truth_rows, agent_rows, shifts=CLOCK_SHIFTS_S):
    """The scene graph's game clock and the agent's scenario time can differ by a
    cycle or two, and not by whole cycles (the stock server's scene graph after a
    game reset lagged by about half a cycle: 3 deg of a 170 deg/s turn). The shift
    that best lines up the agent's gyro heading (yaw_rad, independent of its pose
    estimate, interpolated between cycles) with the truth's heading changes."""
    by_t = {cycle_of(r["t_s"]): r for r in agent_rows if r.get("t_s", 0) > 0}

    def spread(shift):
        d = [wrap_angle(a["yaw_rad"] - t["yaw_rad"]) for t in truth_rows
             if t["t_s"] > 0 and (a := agent_at(by_t, t["t_s"] + shift)) is not None]
        if len(d) < 10:
            return float("inf")
        mean = math.atan2(sum(math.sin(x) for x in d), sum(math.cos(x) for x in d))
        return sum(wrap_angle(x - mean) ** 2 for x in d) / len(d)

    return min(shifts, key=spread)


def pose_errors(prefix, pairs):
    """RMS and max of the position (m) and heading (deg) errors of the agent's pose
    prefix* ("est_" or "odo_") over the (truth row, agent row) pairs."""
    pos = [math.hypot(a[prefix + "x_m"] - t["torso_x_m"], a[prefix + "y_m"] - t["torso_y_m"])
           for t, a in pairs]
    yaw = [abs(math.degrees(wrap_angle(a[prefix + "yaw_rad"] - t["yaw_rad"])))
           for t, a in pairs]
    return {"rms_m": round(rms(pos), 4), "max_m": round(max(pos), 4),
            "rms_deg": round(rms(yaw), 3), "max_deg": round(max(yaw), 3),
            "samples": len(pairs)}


def localisation_metrics(truth_rows, agent_rows, shift_s=0.0):
    """How far the agent's own pose (est_*, the one it acts on) and its walk
    odometry alone (odo_*) were from the truth, per cycle while the scenario ran:
    RMS and max of the position and heading errors, over all of the run and
    over the cycles with a walk command. The truth row at t pairs with the agent
    row at t + shift_s. None without ground truth."""
    by_t = {cycle_of(r["t_s"]): r for r in agent_rows
            if r.get("t_s", 0) > 0 and isinstance(r.get("est_x_m"), float)}
    pairs = [(t, agent_at(by_t, t["t_s"] + shift_s)) for t in truth_rows if t["t_s"] > 0]
    pairs = [(t, a) for t, a in pairs if a is not None]
    if not pairs:
        return None
    # Walking: a walk command, the agent upright (fall_state 0) and the torso up.
    walking = [(t, a) for t, a in pairs
               if has_walk_command(a) and a.get("fall_state", 0) == 0
               and t.get("torso_z_m", 1.0) > FALL_TORSO_Z_M]
    out = {"estimate": pose_errors("est_", pairs)}
    if walking:
        out["estimate_walking"] = pose_errors("est_", walking)
    if isinstance(pairs[0][1].get("odo_x_m"), float):
        out["odometry"] = pose_errors("odo_", pairs)
    return out
