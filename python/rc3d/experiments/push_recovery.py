#!/usr/bin/python3
"""./run experiment push-recovery: the largest push the walk survives, with and
without active balance.

For each push direction (front, back, left, right: where the push moves the
torso, in the robot frame; "front" is a push from behind), while standing and
while walking forward at 0.3 m/s, with the walk's active balance on (the tuned
per-motion sets) and off (the same sets with every balance gain zeroed), and per
seed: bisection on the impulse (N*s, on the torso centre, simserver-lite's
rc3dPush) for the largest push after which the robot does not fall (ground
truth torso z < 0.25 m before the episode ends). Every episode runs in process
(rc3d-episode, the socket path's cycle without sockets). Writes
results/push-recovery/ (or --results DIR): table.md, results.csv, results.json,
push_recovery.png, push_recovery_phase.png (walking: survived against the gait
phase). `--replot [DIR [MORE...]]` rebuilds the table and plots from
DIR/results.json, adding the runs of each MORE/results.json (e.g. a --balance
x2.5,x5 run beside the on/off one), without running an episode.

Is "the largest push survived" a threshold? Not quite: a fall depends on the push
and on where in its gait the robot is, so survival need not be monotone in the
impulse. The bisection assumes it is; --check N then runs N impulses spread
below the bisection's answer, and every row reports the lowest impulse that made
the robot fall among all it tried (lowest_fell_ns) beside the largest survived
below the bisection's boundary (survived_ns). Walking, seed N pushes at a later
phase of the gait cycle than seed N-1 (seeds 1-10 cover one cycle),
so the seeds sample the gait phase as well as the noise.
"""

import argparse
import concurrent.futures
import json
import math
import os
import shutil
import statistics
import sys
import tempfile

import yaml

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
sys.path.insert(0, os.path.join(ROOT, "scenarios", "runner"))
import rc3d_runner  # noqa: E402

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
TYPE0_SETS = os.path.join(ROOT, "walk", "config", "type0")
BASE_SET = os.path.join(ROOT, "walk", "config", "simserver-lite.yaml")


class ExperimentError(Exception):
    pass


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        lo, _, hi = part.partition("-")
        seeds += list(range(int(lo), int(hi) + 1)) if hi else [int(lo)]
    if not seeds or min(seeds) < 0:
        raise ValueError(text)
    return seeds


def choice_list(text, allowed, what):
    items = [x.strip() for x in text.split(",") if x.strip()]
    bad = [x for x in items if x not in allowed]
    if bad or not items:
        raise ExperimentError(f"--{what} {text}: expected a comma list of {', '.join(allowed)}")
    return items


# ----------------------------------------------------------------- walk sets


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


# ----------------------------------------------------------------- one episode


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
    r = rc3d_runner.run_episode(path, build, out, seed=seed, walk_params=walk_params,
                                plots=False, quiet=True)
    if "falls_ground_truth" not in r:
        raise ExperimentError(f"episode {tag}: no ground truth ({r.get('agent_error')})")
    fell = r["falls_ground_truth"] > 0
    tilt = None if fell else peak_tilt_rad(
        rc3d_runner.read_csv(os.path.join(out, tag, "ground_truth.csv")),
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


# ----------------------------------------------------------------- outputs


def summarise(rows):
    """Per (direction, mode, balance): median/min/max over the seeds of the
    largest push survived and of the lowest push that felled the robot."""
    groups = {}
    for r in rows:
        groups.setdefault((r["direction"], r["mode"], r["balance"]), []).append(r)
    table = []
    for (direction, mode, balance), rs in groups.items():
        rs = sorted(rs, key=lambda r: r["seed"])
        vals = [r["survived_ns"] for r in rs if r["survived_ns"] is not None]
        fells = [r["lowest_fell_ns"] for r in rs if r.get("lowest_fell_ns") is not None]
        table.append({"direction": direction, "mode": mode, "balance": balance,
                      "seeds": [r["seed"] for r in rs],
                      "survived_ns_per_seed": [r["survived_ns"] for r in rs],
                      "lowest_fell_ns_per_seed": [r.get("lowest_fell_ns") for r in rs],
                      "median_ns": round(statistics.median(vals), 3) if vals else None,
                      "min_ns": min(vals) if vals else None,
                      "max_ns": max(vals) if vals else None,
                      "lowest_fell_median_ns": (round(statistics.median(fells), 3)
                                                if fells else None),
                      "non_monotone_seeds": [r["seed"] for r in rs
                                             if not r.get("monotone", True)],
                      "fell_unpushed_seeds": [r["seed"] for r in rs
                                              if r["survived_ns"] is None],
                      "capped": any(r["fell_ns"] is None for r in rs)})
        tilts = [t for t in (tilt_at(r, TILT_AT_NS) for r in rs) if t is not None]
        table[-1]["tilt_at_ns"] = TILT_AT_NS
        table[-1]["tilt_median_rad"] = round(statistics.median(tilts), 4) if tilts else None
        table[-1]["tilt_seeds"] = len(tilts)
    return table


def tilt_at(row, impulse_ns):
    """Peak trunk tilt after a push of impulse_ns in one bisection, if it tried that
    impulse and the robot stayed up (JSON keys are strings)."""
    for j, tilt in (row.get("peak_tilt_rad") or {}).items():
        if abs(float(j) - impulse_ns) < 1e-6:
            return tilt
    return None


def paired(rows, direction, mode, balance="on", against="off"):
    """One balance setting against another on the same seeds (same noise, same
    push time): seeds where it survived more, less, the same (within the
    resolution), and the median of the per-seed differences."""
    by = {(r["balance"], r["seed"]): r for r in rows
          if r["direction"] == direction and r["mode"] == mode}
    diffs = []
    for (b, seed), r in sorted(by.items(), key=lambda kv: kv[0][1]):
        other = by.get((against, seed))
        if b != balance or other is None:
            continue
        if r["survived_ns"] is None or other["survived_ns"] is None:
            continue
        diffs.append(r["survived_ns"] - other["survived_ns"])
    if not diffs:
        return None
    eps = 1e-6
    return {"more": sum(d > eps for d in diffs), "less": sum(d < -eps for d in diffs),
            "equal": sum(abs(d) <= eps for d in diffs),
            "median_diff_ns": round(statistics.median(diffs), 3)}


def cell(v):
    return "-" if v is None else f"{v:.2f}"


def markdown(table, rows, args):
    lines = []
    if "on" in args.balance or "off" in args.balance:
        lines += main_table(table, rows, args)
    else:
        lines.append("(neither balance on nor off was run)")
    return more_tables(lines, table, rows, args)


def table_cells(args):
    """(direction, mode, its table label) for every row of a direction x mode table."""
    for direction in args.directions:
        for mode in args.modes:
            yield direction, mode, "stand" if mode == "stand" else f"walk {MODES[mode]:g} m/s"


def balance_columns_table(args, labels, cell_text, by):
    """A direction x mode table with one column per balance label; cell_text(direction,
    mode, label, its table entry or None) -> the cell."""
    lines = ["| direction | mode | " + " | ".join(labels) + " |",
             "|---|---|" + "---|" * len(labels)]
    for direction, mode, walk in table_cells(args):
        cells = [cell_text(direction, mode, b, by.get((direction, mode, b))) for b in labels]
        lines.append(f"| {direction} | {walk} | {' | '.join(cells)} |")
    return lines


def main_table(table, rows, args):
    lines = ["| direction | mode | balance ON: survived, median (min-max) N·s | ON: lowest "
             "fall | balance OFF: survived, median (min-max) N·s | OFF: lowest fall | "
             "ON - OFF, median of seeds | seeds ON more / less / same |",
             "|---|---|---|---|---|---|---|---|"]
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    for direction, mode, walk in table_cells(args):
        cells = []
        for balance in ("on", "off"):
            t = by.get((direction, mode, balance))
            if t is None:
                cells += ["not run", "-"]
                continue
            cap = " (≥ cap)" if t["capped"] else ""
            cells.append(f"{cell(t['median_ns'])} ({cell(t['min_ns'])}-"
                         f"{cell(t['max_ns'])}){cap}")
            cells.append(cell(t["lowest_fell_median_ns"]))
        p = paired(rows, direction, mode)
        diff = f"{p['median_diff_ns']:+.2f}" if p else "-"
        counts = f"{p['more']} / {p['less']} / {p['equal']}" if p else "-"
        lines.append(f"| {direction} | {walk} | {' | '.join(cells)} | {diff} | {counts} |")
    return lines


def more_tables(lines, table, rows, args):
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    notes = []
    lines.append("")
    lines.append(f"Largest impulse on the torso centre (N·s) after which the robot did not "
                 f"fall, bisection in [0, {args.max_impulse:g}] to "
                 f"{bisection_step(args.max_impulse, args.tolerance):.3g} N·s (--tolerance "
                 f"{args.tolerance:g}) "
                 f"plus {args.check} checks below, seeds {args.seeds_text}; \"lowest fall\": "
                 f"median over the seeds of the smallest impulse tried that felled it. Push "
                 f"at {PUSH_AT_S['stand']:g} s standing; walking at {PUSH_AT_S['walk']:g} s "
                 f"+ (seed-1 mod {PHASES_PER_CYCLE}) x {GAIT_CYCLE_S / PHASES_PER_CYCLE:g} s "
                 f"(the gait phase); watched for {AFTER_PUSH_S:g} s after.")
    if any(t.get("tilt_seeds") for t in table):
        labels = list(args.balance)
        lines += ["", f"Peak trunk tilt (ground truth, rad) in the {TILT_WINDOW_S:g} s after a "
                  f"{TILT_AT_NS:g} N·s push, median over the seeds that stayed up (their "
                  "number):", ""]
        lines += balance_columns_table(
            args, labels,
            lambda direction, mode, b, t: "-" if t is None or t.get("tilt_median_rad") is None
            else f"{t['tilt_median_rad']:.3f} ({t['tilt_seeds']})", by)
    others = [b for b in args.balance if b not in ("on", "off")]
    if others:
        lines += ["", "Balance gains scaled (xK: every gain of every set times K, P gains "
                  "capped at 2): largest push survived, median (min-max) N·s; lowest fall; "
                  "where OFF was run, against OFF per seed: median difference (seeds more / "
                  "less / same)", ""]

        def gain_cell(direction, mode, b, t):
            if t is None:
                return "not run"
            vs = paired(rows, direction, mode, b, "off")
            vs = (f"; vs OFF {vs['median_diff_ns']:+.2f} ({vs['more']}/{vs['less']}/"
                  f"{vs['equal']})" if vs else "")
            return (f"{cell(t['median_ns'])} ({cell(t['min_ns'])}-{cell(t['max_ns'])}); "
                    f"{cell(t['lowest_fell_median_ns'])}{vs}")

        lines += balance_columns_table(args, others, gain_cell, by)
    for t in table:
        what = f"{t['direction']} {t['mode']} balance {t['balance']}"
        if t["non_monotone_seeds"]:
            notes.append(f"{what}: a fall below a survived push on seed(s) "
                         f"{', '.join(map(str, t['non_monotone_seeds']))}")
        if t["fell_unpushed_seeds"]:
            notes.append(f"{what}: fell without a push on seed(s) "
                         f"{', '.join(map(str, t['fell_unpushed_seeds']))}")
    if notes:
        lines.append("")
        lines += [f"- {n}" for n in notes]
    return "\n".join(lines) + "\n"


def write_csv(path, rows):
    with open(path, "w") as f:
        f.write("direction,mode,balance,seed,push_t_s,survived_ns,fell_ns,lowest_fell_ns,"
                "monotone,episodes\n")
        blank = lambda v: "" if v is None else v  # noqa: E731
        for r in rows:
            f.write(f"{r['direction']},{r['mode']},{r['balance']},{r['seed']},"
                    f"{r.get('push_t_s', '')},{blank(r['survived_ns'])},{blank(r['fell_ns'])},"
                    f"{blank(r.get('lowest_fell_ns'))},{int(r.get('monotone', True))},"
                    f"{len(r['tried'])}\n")


def plot(path, table, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(args.modes), figsize=(5.5 * len(args.modes), 4),
                             squeeze=False)
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    for ax, mode in zip(axes[0], args.modes):
        n = len(args.balance)
        width = 0.8 / n
        for k, balance in enumerate(args.balance):
            xs, ys, lo, hi = [], [], [], []
            for i, direction in enumerate(args.directions):
                t = by.get((direction, mode, balance))
                if not t or t["median_ns"] is None:
                    continue
                xs.append(i + (k - (n - 1) / 2) * width)
                ys.append(t["median_ns"])
                lo.append(max(0.0, t["median_ns"] - t["min_ns"]))
                hi.append(max(0.0, t["max_ns"] - t["median_ns"]))
            bars = ax.bar(xs, ys, width * 0.95, yerr=[lo, hi], capsize=3,
                          label=f"active balance {balance.upper()}: largest survived")
            fx, fy = [], []
            for x, direction in zip(xs, [d for d in args.directions
                                         if by.get((d, mode, balance)) and
                                         by[(d, mode, balance)]["median_ns"] is not None]):
                t = by[(direction, mode, balance)]
                per_seed = [float("nan") if v is None else v for v in t["survived_ns_per_seed"]]
                ax.plot([x] * len(per_seed), per_seed, ".", color="k", ms=3)
                if t["lowest_fell_median_ns"] is not None:
                    fx.append(x)
                    fy.append(t["lowest_fell_median_ns"])
            ax.plot(fx, fy, "v", color=bars.patches[0].get_facecolor() if bars.patches else None,
                    mec="k", ms=6, label=f"{balance.upper()}: lowest fall (median)")
        ax.set_xticks(range(len(args.directions)))
        ax.set_xticklabels(args.directions)
        ax.set_ylabel("largest push survived (N·s)")
        ax.set_title("standing" if mode == "stand" else f"walking {MODES[mode]:g} m/s")
        ax.grid(True, axis="y", alpha=0.3)
    handles, labels = axes[0][0].get_legend_handles_labels()
    fig.legend(handles, labels, loc="upper center", bbox_to_anchor=(0.5, 0.0), fontsize=8,
               ncol=min(4, len(labels)))
    fig.suptitle("Push recovery: impulse on the torso (median over seeds, bars min-max, "
                 "dots per seed)")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


def plot_phase(path, rows, args):
    """Walking: the largest push survived against when in the gait it came (the
    seeds' push times), one panel per direction, a line per balance setting."""
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    walk = [r for r in rows if MODES.get(r["mode"], 0) > 0]
    if not walk:
        return False
    fig, axes = plt.subplots(1, len(args.directions), figsize=(3.6 * len(args.directions), 3.4),
                             squeeze=False, sharey=True)
    for ax, direction in zip(axes[0], args.directions):
        for balance in args.balance:
            pts = sorted((r["push_t_s"], r["survived_ns"]) for r in walk
                         if r["direction"] == direction and r["balance"] == balance and
                         r["survived_ns"] is not None)
            if pts:
                ax.plot([(t - PUSH_AT_S["walk"]) / GAIT_CYCLE_S for t, _ in pts],
                        [v for _, v in pts], "o-", ms=4, label=f"balance {balance.upper()}")
        ax.set_title(f"{direction}, walking {MODES['walk']:g} m/s")
        ax.set_xlabel(f"push time - {PUSH_AT_S['walk']:g} s, gait cycles ({GAIT_CYCLE_S:g} s)")
        ax.grid(True, alpha=0.3)
    axes[0][0].set_ylabel("largest push survived (N·s)")
    axes[0][0].legend(fontsize=8)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return True


def seeds_text(seeds):
    """[1, 2, 3, 5] -> '1-3,5'."""
    parts, seeds = [], sorted(set(seeds))
    i = 0
    while i < len(seeds):
        j = i
        while j + 1 < len(seeds) and seeds[j + 1] == seeds[j] + 1:
            j += 1
        parts.append(f"{seeds[i]}-{seeds[j]}" if j > i else f"{seeds[i]}")
        i = j + 1
    return ",".join(parts)


def write_outputs(out_dir, rows, args):
    """table.md, results.csv, results.json and the plots; -> (markdown, file list)."""
    table = summarise(rows)
    md = markdown(table, rows, args)
    with open(os.path.join(out_dir, "table.md"), "w") as f:
        f.write(md)
    write_csv(os.path.join(out_dir, "results.csv"), rows)
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump({"directions_deg_robot_frame": DIRECTIONS, "modes_vx_mps": MODES,
                   "push_at_s": PUSH_AT_S, "gait_cycle_s": GAIT_CYCLE_S,
                   "phases_per_cycle": PHASES_PER_CYCLE, "after_push_s": AFTER_PUSH_S,
                   "check": args.check, "command": getattr(args, "command", None),
                   "directions": args.directions, "modes": args.modes, "balance": args.balance,
                   "max_impulse_ns": args.max_impulse, "tolerance_ns": args.tolerance,
                   "seeds": args.seeds, "summary": table, "runs": rows}, f, indent=1,
                  default=str)
    plot(os.path.join(out_dir, "push_recovery.png"), table, args)
    files = "table.md, results.csv, results.json, push_recovery.png"
    if plot_phase(os.path.join(out_dir, "push_recovery_phase.png"), rows, args):
        files += ", push_recovery_phase.png"
    return md, files


def replot(out_dir, merge=()):
    """Table and plots again from out_dir/results.json (no episodes), with the runs
    of the results.json of each folder in `merge` added (runs of the same
    settings: same seeds, bisection and push times)."""
    with open(os.path.join(out_dir, "results.json")) as f:
        data = json.load(f)
    rows = data["runs"]
    for other in merge:
        with open(os.path.join(other, "results.json")) as f:
            more = json.load(f)
        for key in ("tolerance_ns", "max_impulse_ns", "check", "push_at_s", "gait_cycle_s"):
            if more.get(key) != data.get(key):
                raise ExperimentError(f"{other}: {key} {more.get(key)} differs from "
                                      f"{out_dir}'s {data.get(key)}")
        have = {(r["direction"], r["mode"], r["balance"], r["seed"]) for r in rows}
        rows = rows + [r for r in more["runs"]
                       if (r["direction"], r["mode"], r["balance"], r["seed"]) not in have]
        data["seeds"] = sorted(set(data["seeds"]) | set(more["seeds"]))
        data["command"] = f"{data.get('command')} + {more.get('command')}"

    def ordered(key, preferred):
        return sorted({r[key] for r in rows},
                      key=lambda v: (preferred.index(v) if v in preferred else 99, v))

    args = argparse.Namespace(
        directions=ordered("direction", list(DIRECTIONS)),
        modes=ordered("mode", list(MODES)),
        balance=sorted({r["balance"] for r in rows},
                       key=lambda b: ({"on": 0, "off": 1}.get(b, 2), balance_scale(b))),
        tolerance=data["tolerance_ns"], max_impulse=data["max_impulse_ns"],
        check=data.get("check", 0), seeds=data["seeds"], seeds_text=seeds_text(data["seeds"]),
        command=data.get("command"))
    return write_outputs(out_dir, rows, args)


# ----------------------------------------------------------------- main


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="./run experiment push-recovery", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--results", default=os.path.join(ROOT, "results", "push-recovery"),
                    help="output folder (default results/push-recovery)")
    ap.add_argument("--seeds", default="1-10", help="simserver-lite seeds (default 1-10)")
    ap.add_argument("--directions", default="front,back,left,right")
    ap.add_argument("--modes", default="stand,walk", help="stand, walk (0.3 m/s forward)")
    ap.add_argument("--balance", default="on,off",
                    help="active balance settings, a comma list of on (the tuned gains), off "
                    "(all 0) and xK (the tuned gains times K, P gains capped at 2); "
                    "default on,off")
    ap.add_argument("--max-impulse", type=float, default=8.0, help="N*s, bisection top")
    ap.add_argument("--tolerance", type=float, default=0.05, help="N*s, bisection resolution (default 0.05)")
    ap.add_argument("--check", type=int, default=5,
                    help="impulses tried below each bisection's answer (default 5)")
    ap.add_argument("--jobs", type=int, default=2, help="episodes in parallel (default 2)")
    ap.add_argument("--replot", nargs="*", metavar="DIR",
                    help="no episodes: table and plots again from DIR/results.json "
                    "(default --results), adding the runs of every further DIR")
    args = ap.parse_args(argv)
    try:
        args.seeds_text = args.seeds
        args.seeds = parse_seeds(args.seeds)
    except ValueError:
        ap.error(f"--seeds {args.seeds}: expected N, N-M or a comma list")
    try:
        args.directions = choice_list(args.directions, DIRECTIONS, "directions")
        args.modes = choice_list(args.modes, MODES, "modes")
        args.balance = [x.strip() for x in args.balance.split(",") if x.strip()]
        for b in args.balance:
            balance_scale(b)
        if not args.balance or len(set(args.balance)) != len(args.balance):
            raise ExperimentError("--balance: expected a comma list of on, off, xK, each once")
    except ExperimentError as e:
        ap.error(str(e))
    if not 0 < args.tolerance < args.max_impulse <= 100:
        ap.error("need 0 < --tolerance < --max-impulse <= 100 (N*s)")
    if args.check < 0:
        ap.error("--check must be 0 or more")
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    return args


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    if args.replot is not None:
        dirs = args.replot or [args.results]
        try:
            md, files = replot(dirs[0], dirs[1:])
        except (OSError, KeyError, ExperimentError) as e:
            print(f"push-recovery --replot: {e}", file=sys.stderr)
            return 1
        print(md)
        print(f"-> {dirs[0]}/{files}")
        return 0
    args.command = "experiments/push_recovery.py " + " ".join(argv)
    rc3d_runner.tool(args.build, "optimize", "rc3d-episode")  # a clear error if not built
    out_dir = args.results
    os.makedirs(out_dir, exist_ok=True)
    work = tempfile.mkdtemp(prefix="rc3d-push-recovery-")
    try:
        sets = {b: write_walk_sets(os.path.join(work, f"walk-{b}"), balance_scale(b))
                for b in args.balance}
        jobs = [(args.build, work, sets[b], m, d, s, args.max_impulse, args.tolerance,
                 args.check)
                for d in args.directions for m in args.modes for b in args.balance
                for s in args.seeds]
        print(f"push-recovery: {len(jobs)} bisections on {args.jobs} processes", flush=True)
        rows = []
        with concurrent.futures.ProcessPoolExecutor(args.jobs) as pool:
            for r in pool.map(bisect_condition, jobs):
                print(f"  {r['direction']:>5} {r['mode']:>5} balance {r['balance']:>3} seed "
                      f"{r['seed']}: survived {r['survived_ns']} N*s, fell at {r['fell_ns']} "
                      f"(lowest fall {r['lowest_fell_ns']}) "
                      f"({len(r['tried'])} episodes)", flush=True)
                rows.append(r)
    except (rc3d_runner.RunnerError, ExperimentError) as e:
        print(f"push-recovery: {e}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    md, files = write_outputs(out_dir, rows, args)
    print()
    print(md)
    print(f"-> {out_dir}/{files}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
