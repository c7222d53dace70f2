"""What each motion's optimization rewards and penalises.

Every evaluation is one scenario episode (rc3d-episode, the real agent and
simserver-lite's cycle): stand 1 s, walk at the candidate's own top speed (the
walk-vector clamp it carries, so best.yaml states the speed it was scored at),
stop, stand 2 s. Scores are higher-is-better; CMA-ES minimises their negative.

- forward / backward / side / diagonal: the mean speed along the commanded
  direction from 2 s after the command to its end (m/s, from ground truth).
  Drifting off the line or turning away earns nothing for the off-line part.
- turn: the mean turn rate in place (rad/s), minus 1 rad/s per m/s of drift
  (turning on the spot, not walking a circle).
- omni: forward, left, backward, right, turn, diagonal for `segment_s` each
  without a stop; the score is the mean over the segments of
  speed / the best Table 2 figure of that direction (so every direction counts
  alike), and the transitions must not fall.
- A fall (ground truth torso below 0.25 m at any time, the stop included) scores
  -1 - (share of runs that fell) + 0.5 x (share of the walk done before the
  first fall): always below -0.5, i.e. worse than any upright run (whose score
  is at least -0.5 by construction), and an earlier fall is worse.
A candidate's fitness is over several seeds (beam and vision noise): the mean
score when no run fell, else the fall score above.
"""

import math

# The runner's fall height and angle unwrapping: one definition for both.
from rc3d.runner.falls import FALL_TORSO_Z_M
from rc3d.runner.geometry import unwrap

UPRIGHT_FLOOR = -0.5

# Best Table 2 figure per direction (the paper by Shafii et al.; m/s, turn rad/s): the omni
# objective's unit for each segment.
TABLE2_BEST = {"forward": 0.70, "backward": 0.61, "side": 0.51, "turn": math.radians(125),
               "diagonal": 0.51}


def commands(motion, values, defaults):
    """The walk vector(s) a candidate is commanded with: {direction: (vx, vy, omega)}."""
    v = lambda key: values.get(key, defaults.get(key))  # noqa: E731
    if motion == "forward":
        return {"forward": (v("planner.max_vx_mps"), 0.0, 0.0)}
    if motion == "backward":
        return {"backward": (-v("planner.max_vx_back_mps"), 0.0, 0.0)}
    if motion == "side":
        return {"side": (0.0, v("planner.max_vy_mps"), 0.0)}
    if motion == "diagonal":
        c = min(v("planner.max_vx_mps"), v("planner.max_vy_mps"))
        return {"diagonal": (c, c, 0.0)}
    if motion == "turn":
        return {"turn": (0.0, 0.0, v("planner.max_omega_radps"))}
    if motion == "omni":
        fx, bx, sy = v("planner.max_vx_mps"), v("planner.max_vx_back_mps"), v("planner.max_vy_mps")
        w = min(v("planner.max_omega_radps"), 3.0)
        d = min(fx, sy)
        return {"forward": (fx, 0.0, 0.0), "side": (0.0, sy, 0.0), "backward": (-bx, 0.0, 0.0),
                "side-right": (0.0, -sy, 0.0), "turn": (0.0, 0.0, w), "diagonal": (d, d, 0.0)}
    raise ValueError(motion)


def scenario_yaml(motion, cmds, walk_s=8.0, segment_s=3.0, start=(-14.0, 0.0, 0.0)):
    """The scenario file of one evaluation, and the windows [(name, t0, t1, cmd)]."""
    if motion == "backward":
        start = (-2.0, 0.0, 0.0)
    if motion in ("side", "diagonal", "omni"):
        start = (-8.0, -6.0, 0.0) if motion != "omni" else (-8.0, 0.0, 0.0)
    if motion == "turn":
        start = (-8.0, 0.0, 0.0)
    lines, windows, t = [], [], 1.0
    if motion == "omni":
        for name, c in cmds.items():
            lines.append(entry(t, c))
            windows.append((name, t + 1.0, t + segment_s, c))
            t += segment_s
    else:
        (name, c), = cmds.items()
        lines.append(entry(t, c))
        windows.append((name, t + min(2.0, walk_s / 2), t + walk_s, c))
        t += walk_s
    lines.append(f"  - {{t_s: {t:g}, action: stop}}")
    duration = t + 2.0
    text = (f"description: \"optimize {motion}\"\n"
            f"start: {{x_m: {start[0]}, y_m: {start[1]}, rot_deg: {start[2]}}}\n"
            f"duration_s: {duration:g}\n"
            "timeline:\n  - {t_s: 0, action: stop}\n" + "\n".join(lines) + "\n"
            "measure:\n  stand_at_end: true\n")
    return text, windows


def entry(t, c):
    return (f"  - {{t_s: {t:g}, vx_mps: {c[0]:.6f}, vy_mps: {c[1]:.6f}, "
            f"omega_dps: {math.degrees(c[2]):.6f}}}")


def window_score(rows, yaws, name, t0, t1, c):
    """Speed along the command over [t0, t1] (turn: rad/s minus drift), from truth rows."""
    a = min(range(len(rows)), key=lambda i: abs(rows[i]["t_s"] - t0))
    b = min(range(len(rows)), key=lambda i: abs(rows[i]["t_s"] - t1))
    dt = rows[b]["t_s"] - rows[a]["t_s"]
    if dt <= 0:
        return 0.0
    dx = rows[b]["torso_x_m"] - rows[a]["torso_x_m"]
    dy = rows[b]["torso_y_m"] - rows[a]["torso_y_m"]
    if name == "turn":
        rate = (yaws[b] - yaws[a]) / dt * (1 if c[2] >= 0 else -1)
        return rate - math.hypot(dx, dy) / dt
    h = yaws[a]
    v = math.hypot(c[0], c[1])
    ux = (c[0] * math.cos(h) - c[1] * math.sin(h)) / v
    uy = (c[0] * math.sin(h) + c[1] * math.cos(h)) / v
    return (dx * ux + dy * uy) / dt


def score_run(motion, truth_rows, windows):
    """One run -> {"score", "fell", "fell_at_s", "speeds": {window: value}}."""
    rows = [r for r in truth_rows if r["t_s"] >= 0]
    walk_from, walk_to = windows[0][1] - 1.0, windows[-1][2]
    if not rows:
        return {"score": None, "fell": True, "fell_at_s": 0.0, "done": 0.0, "speeds": {}}
    fell_at = next((r["t_s"] for r in rows if r["torso_z_m"] < FALL_TORSO_Z_M), None)
    if fell_at is not None:
        done = min(max((fell_at - walk_from) / (walk_to - walk_from), 0.0), 1.0)
        return {"score": None, "fell": True, "fell_at_s": fell_at, "done": done, "speeds": {}}
    yaws = unwrap([r["yaw_rad"] for r in rows])
    speeds = {name: window_score(rows, yaws, name, t0, t1, c) for name, t0, t1, c in windows}
    if motion == "omni":
        unit = {n: TABLE2_BEST["side" if n.startswith("side") else n] for n in speeds}
        score = sum(speeds[n] / unit[n] for n in speeds) / len(speeds)
    else:
        score = next(iter(speeds.values()))
    return {"score": max(score, UPRIGHT_FLOOR), "fell": False, "fell_at_s": None, "speeds": speeds}


def fitness(runs):
    """Several seeds' runs -> one higher-is-better number (see the module text)."""
    fallen = [r for r in runs if r["fell"]]
    if not fallen:
        return sum(r["score"] for r in runs) / len(runs)
    share = len(fallen) / len(runs)
    done = sum(r.get("done", 1.0) if r["fell"] else 1.0 for r in runs) / len(runs)
    return -1.0 - share + 0.5 * done
