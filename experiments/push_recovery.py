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
results/push-recovery/: table.md, results.csv, results.json, push_recovery.png.
"""

import argparse
import concurrent.futures
import json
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
AFTER_PUSH_S = 3.0  # a fall shows within this (the torso is down in < 1.5 s)
BALANCE_KEYS = ("kp_pitch", "ki_pitch", "kd_pitch", "kp_roll", "ki_roll", "kd_roll")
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


def write_walk_sets(folder, balance_on):
    """The type-0 per-motion sets and the base set as a --walk-params folder; with
    balance off every active-balance gain of every set is 0 (the agent blends the
    sets while walking, so each of them must have it off)."""
    os.makedirs(folder, exist_ok=True)
    sources = {name: os.path.join(TYPE0_SETS, name) for name in os.listdir(TYPE0_SETS)
               if name.endswith(".yaml")}
    sources["base.yaml"] = BASE_SET
    for name, path in sources.items():
        with open(path) as f:
            params = yaml.safe_load(f) or {}
        if not balance_on:
            params.setdefault("balance", {})
            params["balance"].update({k: 0.0 for k in BALANCE_KEYS})
        with open(os.path.join(folder, name), "w") as f:
            yaml.safe_dump(params, f, sort_keys=False)
    return folder


# ----------------------------------------------------------------- one episode


def scenario_text(mode, direction, impulse_ns):
    t_push = PUSH_AT_S[mode]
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


def episode_falls(build, work, walk_params, mode, direction, impulse_ns, seed):
    """True if the robot fell (ground truth) in one in-process episode."""
    tag = f"{mode}-{direction}-{os.path.basename(walk_params)}-s{seed}-{impulse_ns:.4f}"
    path = os.path.join(work, tag + ".yaml")
    with open(path, "w") as f:
        f.write(scenario_text(mode, direction, impulse_ns))
    out = os.path.join(work, "runs", tag)
    r = rc3d_runner.run_episode(path, build, out, seed=seed, walk_params=walk_params,
                                plots=False, quiet=True)
    if "falls_ground_truth" not in r:
        raise ExperimentError(f"episode {tag}: no ground truth ({r.get('agent_error')})")
    shutil.rmtree(out, ignore_errors=True)
    return r["falls_ground_truth"] > 0


def bisect_condition(job):
    """Largest impulse survived for one (direction, mode, balance, seed)."""
    build, work, walk_params, mode, direction, seed, max_ns, tol_ns = job
    tried = {}

    def falls(j):
        tried[round(j, 4)] = episode_falls(build, work, walk_params, mode, direction, j, seed)
        return tried[round(j, 4)]

    row = {"direction": direction, "mode": mode, "seed": seed,
           "balance": "on" if walk_params.endswith("on") else "off"}
    if falls(0.0):
        return {**row, "survived_ns": None, "fell_ns": 0.0, "tried": tried,
                "note": "fell without a push"}
    if not falls(max_ns):
        return {**row, "survived_ns": max_ns, "fell_ns": None, "tried": tried,
                "note": f"survived the largest push tried ({max_ns:g} N*s)"}
    lo, hi = 0.0, max_ns
    while hi - lo > tol_ns:
        mid = 0.5 * (lo + hi)
        if falls(mid):
            hi = mid
        else:
            lo = mid
    return {**row, "survived_ns": round(lo, 4), "fell_ns": round(hi, 4), "tried": tried}


# ----------------------------------------------------------------- outputs


def summarise(rows):
    """Per (direction, mode, balance): median/min/max over the seeds."""
    groups = {}
    for r in rows:
        groups.setdefault((r["direction"], r["mode"], r["balance"]), []).append(r)
    table = []
    for (direction, mode, balance), rs in groups.items():
        vals = [r["survived_ns"] for r in rs if r["survived_ns"] is not None]
        table.append({"direction": direction, "mode": mode, "balance": balance,
                      "seeds": [r["seed"] for r in rs],
                      "survived_ns_per_seed": [r["survived_ns"] for r in rs],
                      "median_ns": round(statistics.median(vals), 3) if vals else None,
                      "min_ns": min(vals) if vals else None,
                      "max_ns": max(vals) if vals else None,
                      "capped": any(r["fell_ns"] is None for r in rs)})
    return table


def cell(v):
    return "-" if v is None else f"{v:.2f}"


def markdown(table, args):
    lines = ["| direction | mode | balance ON: median (min-max) N·s | balance OFF: median "
             "(min-max) N·s | ON - OFF |", "|---|---|---|---|---|"]
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    for direction in args.directions:
        for mode in args.modes:
            cells, med = [], {}
            for balance in ("on", "off"):
                t = by.get((direction, mode, balance))
                if t is None:
                    cells.append("not run")
                    continue
                med[balance] = t["median_ns"]
                cap = " (≥ cap)" if t["capped"] else ""
                cells.append(f"{cell(t['median_ns'])} ({cell(t['min_ns'])}-{cell(t['max_ns'])})"
                             f"{cap}")
            diff = (f"{med['on'] - med['off']:+.2f}" if med.get("on") is not None and
                    med.get("off") is not None else "-")
            walk = "stand" if mode == "stand" else f"walk {MODES[mode]:g} m/s"
            lines.append(f"| {direction} | {walk} | {cells[0]} | {cells[1]} | {diff} |")
    lines.append("")
    lines.append(f"Largest impulse on the torso centre (N·s) after which the robot did not "
                 f"fall, bisection to {args.tolerance:g} N·s in [0, {args.max_impulse:g}], "
                 f"seeds {args.seeds_text}; push at {PUSH_AT_S['stand']:g} s (stand) / "
                 f"{PUSH_AT_S['walk']:g} s (walk), watched for {AFTER_PUSH_S:g} s.")
    return "\n".join(lines) + "\n"


def write_csv(path, rows):
    with open(path, "w") as f:
        f.write("direction,mode,balance,seed,survived_ns,fell_ns,episodes\n")
        for r in rows:
            f.write(f"{r['direction']},{r['mode']},{r['balance']},{r['seed']},"
                    f"{'' if r['survived_ns'] is None else r['survived_ns']},"
                    f"{'' if r['fell_ns'] is None else r['fell_ns']},{len(r['tried'])}\n")


def plot(path, table, args):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    fig, axes = plt.subplots(1, len(args.modes), figsize=(5.5 * len(args.modes), 4),
                             squeeze=False)
    by = {(t["direction"], t["mode"], t["balance"]): t for t in table}
    for ax, mode in zip(axes[0], args.modes):
        for k, balance in enumerate(args.balance):
            xs, ys, lo, hi = [], [], [], []
            for i, direction in enumerate(args.directions):
                t = by.get((direction, mode, balance))
                if not t or t["median_ns"] is None:
                    continue
                xs.append(i + (k - 0.5) * 0.38 if len(args.balance) > 1 else i)
                ys.append(t["median_ns"])
                lo.append(max(0.0, t["median_ns"] - t["min_ns"]))
                hi.append(max(0.0, t["max_ns"] - t["median_ns"]))
            ax.bar(xs, ys, 0.36, yerr=[lo, hi], capsize=3,
                   label=f"active balance {balance.upper()}")
        ax.set_xticks(range(len(args.directions)))
        ax.set_xticklabels(args.directions)
        ax.set_ylabel("largest push survived (N·s)")
        ax.set_title("standing" if mode == "stand" else f"walking {MODES[mode]:g} m/s")
        ax.grid(True, axis="y", alpha=0.3)
        ax.legend(fontsize=8)
    fig.suptitle("Push recovery (median over seeds, bars min-max)")
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)


# ----------------------------------------------------------------- main


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="./run experiment push-recovery", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--results", default="results")
    ap.add_argument("--seeds", default="1-3", help="simserver-lite seeds (default 1-3)")
    ap.add_argument("--directions", default="front,back,left,right")
    ap.add_argument("--modes", default="stand,walk", help="stand, walk (0.3 m/s forward)")
    ap.add_argument("--balance", default="on,off", help="active balance on, off or both")
    ap.add_argument("--max-impulse", type=float, default=8.0, help="N*s, bisection top")
    ap.add_argument("--tolerance", type=float, default=0.25, help="N*s, bisection resolution")
    ap.add_argument("--jobs", type=int, default=2, help="episodes in parallel (default 2)")
    args = ap.parse_args(argv)
    try:
        args.seeds_text = args.seeds
        args.seeds = parse_seeds(args.seeds)
    except ValueError:
        ap.error(f"--seeds {args.seeds}: expected N, N-M or a comma list")
    try:
        args.directions = choice_list(args.directions, DIRECTIONS, "directions")
        args.modes = choice_list(args.modes, MODES, "modes")
        args.balance = choice_list(args.balance, ("on", "off"), "balance")
    except ExperimentError as e:
        ap.error(str(e))
    if not 0 < args.tolerance < args.max_impulse <= 100:
        ap.error("need 0 < --tolerance < --max-impulse <= 100 (N*s)")
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    return args


def main(argv=None):
    args = parse_args(argv)
    rc3d_runner.tool(args.build, "optimize", "rc3d-episode")  # a clear error if not built
    out_dir = os.path.join(args.results, "push-recovery")
    os.makedirs(out_dir, exist_ok=True)
    work = tempfile.mkdtemp(prefix="rc3d-push-recovery-")
    try:
        sets = {b: write_walk_sets(os.path.join(work, f"walk-{b}"), b == "on")
                for b in args.balance}
        jobs = [(args.build, work, sets[b], m, d, s, args.max_impulse, args.tolerance)
                for d in args.directions for m in args.modes for b in args.balance
                for s in args.seeds]
        print(f"push-recovery: {len(jobs)} bisections on {args.jobs} processes", flush=True)
        rows = []
        with concurrent.futures.ProcessPoolExecutor(args.jobs) as pool:
            for r in pool.map(bisect_condition, jobs):
                print(f"  {r['direction']:>5} {r['mode']:>5} balance {r['balance']:>3} seed "
                      f"{r['seed']}: survived {r['survived_ns']} N*s, fell at {r['fell_ns']} "
                      f"({len(r['tried'])} episodes)", flush=True)
                rows.append(r)
    except (rc3d_runner.RunnerError, ExperimentError) as e:
        print(f"push-recovery: {e}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    table = summarise(rows)
    md = markdown(table, args)
    with open(os.path.join(out_dir, "table.md"), "w") as f:
        f.write(md)
    write_csv(os.path.join(out_dir, "results.csv"), rows)
    with open(os.path.join(out_dir, "results.json"), "w") as f:
        json.dump({"directions_deg_robot_frame": DIRECTIONS, "modes_vx_mps": MODES,
                   "push_at_s": PUSH_AT_S, "after_push_s": AFTER_PUSH_S,
                   "max_impulse_ns": args.max_impulse, "tolerance_ns": args.tolerance,
                   "seeds": args.seeds, "summary": table, "runs": rows}, f, indent=1,
                  default=str)
    plot(os.path.join(out_dir, "push_recovery.png"), table, args)
    print()
    print(md)
    print(f"-> {out_dir}/table.md, results.csv, results.json, push_recovery.png")
    return 0


if __name__ == "__main__":
    sys.exit(main())
