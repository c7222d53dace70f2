"""Push recovery, one condition: the episode with a push (in process, rc3d-episode),
the walk sets with the active balance scaled, and the bisection for the largest
push survived. The experiment, its options and its outputs: push_recovery.py."""

import math
import os
import shutil

import yaml

from rc3d.paths import repo_path
from rc3d.runner.csvio import read_csv
from rc3d.runner.episode import run_episode

DIRECTIONS = {"front": 0.0, "back": 180.0, "left": 90.0, "right": -90.0}
MODES = {"stand": 0.0, "walk": 0.3}  # forward command, m/s
PUSH_AT_S = {"stand": 2.0, "walk": 3.0}  # standing still / 2.5 s into the walk
TILT_WINDOW_S = 1.5  # peak trunk tilt over this long after the push
TILT_AT_NS = 2.0  # the impulse the table compares the trunk tilt at (a bisection midpoint)
GAIT_CYCLE_S = 0.34  # two steps of 0.17 s (the base set walks 0.3 m/s)
PHASES_PER_CYCLE = 10
AFTER_PUSH_S = 3.0  # a fall shows within this (the torso is down in < 1.5 s)
BALANCE_KEYS = ("kp_pitch", "ki_pitch", "kd_pitch", "kp_roll", "ki_roll", "kd_roll")
# walk/config/walk-defaults.yaml's balance gains, for a set that leaves one out.
DEFAULT_GAINS = {"kp_pitch": 0.5, "kp_roll": 0.5}
TYPE0_SETS = repo_path("walk", "config", "type0")
BASE_SET = repo_path("walk", "config", "simserver-lite.yaml")


class ExperimentError(Exception):
    """A bad option or a run that cannot go on, with the reason for the user."""


GAIN_MAX = 2.0  # the P gains' range (ActiveBalanceParams::fields)


def balance_scale(label):
    """'on' -> 1, 'off' -> 0, 'xK' -> K: the factor on every balance gain."""
    if label == "on":
        return 1.0
    if label == "off":
        return 0.0
    if label.startswith("x"):
        try:
            k = float(label[1:])
        except ValueError:
            k = -1.0
        if k > 0:
            return k
    raise ExperimentError(f"balance '{label}': expected on, off or xK (K > 0, gains x K)")


def write_walk_sets(folder, scale):
    """The type-0 per-motion sets and the base set as a --walk-params folder with
    every active-balance gain times `scale` (True = 1, False = 0: off), capped at
    GAIN_MAX; the agent blends the sets while walking, so each of them gets it."""
    scale = float(scale)
    os.makedirs(folder, exist_ok=True)
    sources = {name: os.path.join(TYPE0_SETS, name) for name in os.listdir(TYPE0_SETS)
               if name.endswith(".yaml")}
    sources["base.yaml"] = BASE_SET
    for name, path in sources.items():
        with open(path) as f:
            params = yaml.safe_load(f) or {}
        if scale != 1.0:
            bal = params.setdefault("balance", {})
            for k in BALANCE_KEYS:
                v = bal.get(k, DEFAULT_GAINS.get(k, 0.0)) * scale
                bal[k] = min(v, GAIN_MAX) if k.startswith("kp") else v
        with open(os.path.join(folder, name), "w") as f:
            yaml.safe_dump(params, f, sort_keys=False)
    return folder


def push_time_s(mode, seed):
    """When the push comes: standing at a fixed time; walking, seed N a further
    1/PHASES_PER_CYCLE of the gait cycle on from seed N-1."""
    if MODES[mode] == 0:
        return PUSH_AT_S[mode]
    k = (seed - 1) % PHASES_PER_CYCLE
    return round(PUSH_AT_S[mode] + k * GAIT_CYCLE_S / PHASES_PER_CYCLE, 3)


def scenario_text(mode, direction, impulse_ns, seed=1):
    t_push = push_time_s(mode, seed)
    lines = ["description: push-recovery episode",
             "start: {x_m: -5.0, y_m: 0.0, rot_deg: 0}",
             f"duration_s: {t_push + AFTER_PUSH_S:g}",
             "timeline:",
             "  - {t_s: 0, action: stop}"]
    if MODES[mode] > 0:
        lines.append(f"  - {{t_s: 0.5, vx_mps: {MODES[mode]:g}}}")
    if impulse_ns > 0:
        lines.append(f"  - {{t_s: {t_push:g}, action: push, push: {{dir_deg: "
                     f"{DIRECTIONS[direction]:g}, impulse_ns: {impulse_ns:.4f}}}}}")
    return "\n".join(lines) + "\n"


def peak_tilt_rad(truth_rows, t_push_s):
    """Largest trunk tilt (ground truth, hypot of roll and pitch) in the
    TILT_WINDOW_S after the push; None without samples."""
    tilt = [math.hypot(r["roll_rad"], r["pitch_rad"]) for r in truth_rows
            if t_push_s <= r["t_s"] <= t_push_s + TILT_WINDOW_S]
    return round(max(tilt), 4) if tilt else None


def run_push_episode(build, work, walk_params, mode, direction, impulse_ns, seed):
    """One in-process episode -> (fell (ground truth), peak trunk tilt after the
    push in rad, None if it fell)."""
    tag = f"{mode}-{direction}-{os.path.basename(walk_params)}-s{seed}-{impulse_ns:.4f}"
    path = os.path.join(work, tag + ".yaml")
    with open(path, "w") as f:
        f.write(scenario_text(mode, direction, impulse_ns, seed))
    out = os.path.join(work, "runs", tag)
    r = run_episode(path, build, out, seed=seed, walk_params=walk_params,
                                plots=False, quiet=True)
    if "falls_ground_truth" not in r:
        raise ExperimentError(f"episode {tag}: no ground truth ({r.get('agent_error')})")
    fell = r["falls_ground_truth"] > 0
    tilt = None if fell else peak_tilt_rad(
        read_csv(os.path.join(out, tag, "ground_truth.csv")),
        push_time_s(mode, seed))
    shutil.rmtree(out, ignore_errors=True)
    return fell, tilt


def episode_falls(build, work, walk_params, mode, direction, impulse_ns, seed):
    """True if the robot fell (ground truth) in one in-process episode."""
    return run_push_episode(build, work, walk_params, mode, direction, impulse_ns, seed)[0]


def bisect_threshold(falls, max_ns, tol_ns, check=0):
    """Largest impulse survived by bisection on [0, max_ns] to tol_ns, falls(j) ->
    bool. Then `check` impulses spread evenly below the answer test the
    assumption that a smaller push is survived too. Returns survived_ns (largest
    survived below the boundary; None if it fell without a push), fell_ns (the
    boundary's falling end; None if max_ns was survived), lowest_fell_ns (lowest
    impulse tried that fell), monotone (no fall below a survived impulse among
    those tried) and tried {impulse: fell}."""
    tried = {}

    def run(j):
        j = round(j, 4)
        if j not in tried:
            tried[j] = bool(falls(j))
        return tried[j]

    out = {"tried": tried}
    if run(0.0):
        out.update(survived_ns=None, fell_ns=0.0, note="fell without a push")
    elif not run(max_ns):
        out.update(survived_ns=max_ns, fell_ns=None,
                   note=f"survived the largest push tried ({max_ns:g} N*s)")
    else:
        lo, hi = 0.0, max_ns
        while hi - lo > tol_ns + 1e-9:
            mid = 0.5 * (lo + hi)
            if run(mid):
                hi = mid
            else:
                lo = mid
        out.update(survived_ns=round(lo, 4), fell_ns=round(hi, 4))
        for k in range(1, check + 1):
            run(lo * k / (check + 1))
    fell = sorted(j for j, f in tried.items() if f)
    survived = [j for j, f in tried.items() if not f]
    out["lowest_fell_ns"] = fell[0] if fell else None
    out["monotone"] = not (fell and survived and fell[0] < max(survived))
    return out


def bisection_step(max_ns, tol_ns):
    """The width the bisection on [0, max_ns] ends with: halved until <= tol_ns."""
    step = max_ns
    while step > tol_ns + 1e-9:
        step /= 2
    return step


def bisect_condition(job):
    """Largest impulse survived for one (direction, mode, balance, seed)."""
    build, work, walk_params, mode, direction, seed, max_ns, tol_ns, check = job
    row = {"direction": direction, "mode": mode, "seed": seed,
           "balance": os.path.basename(walk_params)[len("walk-"):],
           "push_t_s": push_time_s(mode, seed)}
    tilts = {}

    def falls(j):
        fell, tilts[round(j, 4)] = run_push_episode(build, work, walk_params, mode, direction,
                                                    j, seed)
        return fell

    r = bisect_threshold(falls, max_ns, tol_ns, check)
    return {**row, **r, "peak_tilt_rad": tilts}
