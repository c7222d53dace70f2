"""The figures of one run (report.json): distance, speed over the scenario's window,
turn rate, return to start, falls, trunk attitude, the stand at the end, the agent's
localisation. Each `measure` entry of the scenario file has a step of its own."""

import math

from rc3d.runner.falls import FALL_TORSO_Z_M, count_falls
from rc3d.runner.geometry import rms
from rc3d.runner.localisation import clock_shift_s, localisation_metrics

# stand_at_end: stable when, over the last second, the torso is up and tilts less
# than this and moves slower than this.
STAND_TILT_DEG = 15.0
STAND_SPEED_MPS = 0.05
PATH_SAMPLE_S = 0.1  # the path length counts steps this far apart, not the sway


def at_time(track, t):
    """Sample of track [(t, x, y, yaw_unwrapped)] nearest to t."""
    return min(track, key=lambda s: abs(s[0] - t))


def path_metrics(track, start, end):
    """Path length from samples PATH_SAMPLE_S apart, displacement, start and end."""
    length, last = 0.0, None
    for s in track:
        if s[0] < 0:
            continue
        if last is None or s[0] - last[0] >= PATH_SAMPLE_S:
            if last is not None:
                length += math.hypot(s[1] - last[1], s[2] - last[2])
            last = s
    return {"distance_m": round(length, 4),
            "displacement_m": round(math.hypot(end[1] - start[1], end[2] - start[2]), 4),
            "start_xy_m": [round(start[1], 4), round(start[2], 4)],
            "end_xy_m": [round(end[1], 4), round(end[2], 4)]}


def speed_metrics(scn, track, start, window):
    """Speed between the window's ends (Table 2: from_s 2, to_s 22), and its part
    along the commanded direction in the start heading; none when the run ended
    inside the window."""
    t0, t1 = window["from_s"], window["to_s"]
    covered = track[0][0] <= t0 + 0.05 and track[-1][0] >= t1 - 0.05
    a, b = at_time(track, t0), at_time(track, min(t1, track[-1][0]))
    dt = b[0] - a[0]
    m = {"speed_window_s": [round(a[0], 3), round(b[0], 3)]}
    if dt <= 0:
        return m
    dx, dy = b[1] - a[1], b[2] - a[2]
    speed = round(math.hypot(dx, dy) / dt, 4)
    cmd = [e for e in scn["timeline"] if e["t_s"] <= t0][-1]
    v = math.hypot(cmd["vx_mps"], cmd["vy_mps"])
    along = None
    if v > 0:
        h = start[3]
        ux = (cmd["vx_mps"] * math.cos(h) - cmd["vy_mps"] * math.sin(h)) / v
        uy = (cmd["vx_mps"] * math.sin(h) + cmd["vy_mps"] * math.cos(h)) / v
        along = round((dx * ux + dy * uy) / dt, 4)
    if covered:
        m["speed_mps"] = speed
        m["speed_along_command_mps"] = along
    else:
        # The run ended (a fall) inside the window: no Table 2 speed.
        m["speed_mps"] = None
        m["speed_until_stop_mps"] = speed
        m["speed_window_incomplete"] = True
    return m


def turn_metrics(track, end, turn):
    """Time for `turns` full turns from from_s and the rate (Table 2: 10 turns); the
    turns done and the mean rate when the run ended first."""
    n = turn["turns"]
    base = at_time(track, turn["from_s"])
    done_t = next((s[0] for s in track
                   if s[0] >= base[0] and abs(s[3] - base[3]) >= 2 * math.pi * n), None)
    if done_t is not None:
        return {"turn_time_s": round(done_t - base[0], 3),
                "turn_dps": round(360.0 * n / (done_t - base[0]), 3), "turns_completed": n}
    span = end[0] - base[0]
    turned = abs(end[3] - base[3])
    return {"turns_completed": round(turned / (2 * math.pi), 3),
            "turn_dps": round(math.degrees(turned) / span, 3) if span > 0 else 0.0,
            "turn_incomplete": True}


def return_metrics(start, end, rule):
    err = math.hypot(end[1] - start[1], end[2] - start[2])
    return {"final_position_error_m": round(err, 4),
            "final_position_error_max_m": rule["max_error_m"],
            "returned_to_start": err <= rule["max_error_m"]}


def fall_metrics(truth_rows, scene_rows, summary):
    """Falls: the agent's detector, confirmed by ground truth (else the scene graph)."""
    m, measured = {}, 0
    if truth_rows:
        measured = m["falls_ground_truth"] = count_falls(truth_rows)
    elif scene_rows:
        measured = m["falls_scene_graph"] = count_falls(scene_rows)
    m["falls_agent"] = summary.get("falls", 0) if summary else None
    m["falls"] = max(measured, m["falls_agent"] or 0)
    return m


def attitude_metrics(agent_rows, truth_rows):
    """Trunk pitch and roll RMS while the scenario ran: the agent's estimate and the truth."""
    m = {}
    run_rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    if run_rows:
        m["trunk_pitch_rms_deg"] = round(math.degrees(rms([r["pitch_rad"] for r in run_rows])), 3)
        m["trunk_roll_rms_deg"] = round(math.degrees(rms([r["roll_rad"] for r in run_rows])), 3)
    tr = [r for r in truth_rows if r["t_s"] > 0]
    if tr:
        m["trunk_pitch_rms_deg_ground_truth"] = round(
            math.degrees(rms([r["pitch_rad"] for r in tr])), 3)
        m["trunk_roll_rms_deg_ground_truth"] = round(
            math.degrees(rms([r["roll_rad"] for r in tr])), 3)
    return m


def stand_at_end(truth_rows, t_end):
    """The last second of ground truth: torso height, speed, largest tilt, stable?
    None with fewer than two samples there."""
    last = [r for r in truth_rows if r["t_s"] >= t_end - 1.0]
    if len(last) < 2:
        return None
    sp = math.hypot(last[-1]["torso_x_m"] - last[0]["torso_x_m"],
                    last[-1]["torso_y_m"] - last[0]["torso_y_m"]) / max(
        last[-1]["t_s"] - last[0]["t_s"], 1e-6)
    tilt = max(math.degrees(math.hypot(r["roll_rad"], r["pitch_rad"])) for r in last)
    return {"torso_z_m": round(last[-1]["torso_z_m"], 4), "speed_mps": round(sp, 4),
            "max_tilt_deg": round(tilt, 3),
            "stable": last[-1]["torso_z_m"] > FALL_TORSO_Z_M and sp < STAND_SPEED_MPS and
            tilt < STAND_TILT_DEG}


def localisation_block(truth_rows, scene_rows, agent_rows):
    """The agent's own pose against the truth: ground truth, else the scene graph
    (its game clock matches the agent's scenario time to a cycle or two)."""
    shift = 0.0 if truth_rows else clock_shift_s(list(scene_rows), agent_rows)
    loc = localisation_metrics(truth_rows or list(scene_rows), agent_rows, shift)
    if loc:
        loc["truth"] = ("ground truth" if truth_rows else
                        f"scene graph, its clock shifted by {shift:+.3f} s to the agent's "
                        "(the shift that best lines up the gyro heading)")
    return loc


def compute_metrics(scn, track, truth_rows, agent_rows, summary, source, scene_rows=()):
    """track: [(t since PlayOn, x, y, yaw unwrapped)] from ground truth or the agent."""
    m = {"position_source": source}
    if not track:
        m["error"] = "no positions recorded"
        return m
    start, end = at_time(track, 0.0), track[-1]
    meas = scn["measure"]
    m.update(path_metrics(track, start, end))
    if "speed" in meas:
        m.update(speed_metrics(scn, track, start, meas["speed"]))
    if "turn" in meas:
        m.update(turn_metrics(track, end, meas["turn"]))
    if "return_to_start" in meas:
        m.update(return_metrics(start, end, meas["return_to_start"]))
    m.update(fall_metrics(truth_rows, scene_rows, summary))
    m.update(attitude_metrics(agent_rows, truth_rows))
    if meas.get("stand_at_end") and truth_rows:
        stand = stand_at_end(truth_rows, end[0])
        if stand:
            m["stand_at_end"] = stand
    loc = localisation_block(truth_rows, scene_rows, agent_rows)
    if loc:
        m["localisation"] = loc
    if "min_distance_m" in meas:
        m["min_distance_m"] = meas["min_distance_m"]
        m["covered_min_distance"] = m["displacement_m"] >= meas["min_distance_m"]
    return m
