#!/usr/bin/python3
"""Tune walk parameters end to end: rc3d-agent over TCP against simserver-lite.

Each candidate is a walk parameter file (walk/params YAML: a base file plus the
searched keys) written to a scratch folder. It is scored by running scenarios
through the scenario runner (scenarios/runner/run_scenario.py, as a
subprocess, sync mode, speeds from the server's ground truth) over several
seeds. A random local search (Gaussian steps around the best file so far,
shrinking when no improvement is found) keeps the best candidate.

Score, higher is better, per run (then averaged):
  speed runs:   min(measured / commanded, 1 + over_cap)      (turn: deg/s likewise)
  return runs:  1 - error_m / 0.3 m, at least -fall_penalty   (paper-scenario-1)
  a fall:       -fall_penalty (and no speed credit)
Commanded speeds are read from each report's timeline.

Example (re-tune for robot type 0 from the current simserver-lite set):
  /usr/bin/python3 walk/tools/tune.py --build build/tune \\
      --base walk/config/simserver-lite.yaml --iterations 60 --seeds 1,2 \\
      --out /tmp/tuned.yaml
Search space: --space KEY=LO:HI ... (section.key, e.g. planner.step_period_s=0.15:0.22);
the default space is printed by --help-space.
"""

import argparse
import concurrent.futures as cf
import json
import math
import os
import random
import shutil
import subprocess
import sys
import tempfile

ROOT = os.path.dirname(os.path.dirname(os.path.dirname(os.path.abspath(__file__))))
RUNNER = os.path.join(ROOT, "scenarios", "runner", "run_scenario.py")

DEFAULT_SPACE = {
    "planner.step_period_s": (0.15, 0.22),
    "planner.double_support_ratio": (0.05, 0.25),
    "swing.step_height_m": (0.03, 0.07),
    "pose.torso_drop_m": (0.04, 0.07),
    "pose.torso_pitch_rad": (0.0, 0.12),
    "preview.com_height_m": (0.20, 0.26),
    "balance.kp_pitch": (0.2, 1.0),
    "balance.kp_roll": (0.2, 1.0),
    "planner.stance_width_extra_m": (0.0, 0.02),
}
DEFAULT_SCENARIOS = ["table2-forward", "table2-backward", "table2-side", "table2-turn",
                     "paper-scenario-1"]


def read_flat_yaml(path):
    """The two-level `section: {key: value}` subset of YAML the walk files use."""
    out, section = {}, None
    with open(path) as f:
        for line in f:
            body = line.split("#", 1)[0].rstrip()
            if not body.strip():
                continue
            if not body.startswith(" ") and body.endswith(":"):
                section = body[:-1].strip()
            elif section and ":" in body:
                k, v = body.split(":", 1)
                out[f"{section}.{k.strip()}"] = v.strip()
    return out


def write_yaml(path, values, header=""):
    sections = {}
    for k, v in values.items():
        s, key = k.split(".", 1)
        sections.setdefault(s, []).append((key, v))
    with open(path, "w") as f:
        f.write(header)
        for s, items in sections.items():
            f.write(f"{s}:\n")
            for key, v in items:
                f.write(f"  {key}: {v:.6g}\n" if isinstance(v, float) else f"  {key}: {v}\n")


def run_one(build, params, scenario, seed, scratch):
    d = tempfile.mkdtemp(prefix="run", dir=scratch)
    cmd = [sys.executable, RUNNER, "--build", build, "--no-plots", "--quiet", "--results", d,
           "--seed", str(seed), "--walk-params", params, scenario]
    subprocess.run(cmd, cwd=ROOT, capture_output=True, timeout=600)
    try:
        with open(os.path.join(d, scenario, "report.json")) as f:
            return json.load(f)
    except (OSError, ValueError):
        return None
    finally:
        shutil.rmtree(d, ignore_errors=True)


def commanded(report):
    """(kind, value): the largest commanded speed (m/s) or turn (deg/s) of the timeline."""
    speed = turn = 0.0
    for e in report.get("timeline", []):
        speed = max(speed, math.hypot(e.get("vx_mps", 0) or 0, e.get("vy_mps", 0) or 0))
        turn = max(turn, abs(e.get("omega_dps", 0) or 0))
    return speed, turn


def score_run(report, fall_penalty, over_cap):
    if report is None:
        return -fall_penalty, "error"
    falls = report.get("falls") or 0
    if falls or not report.get("completed", False):
        return -fall_penalty, "fell"
    if report.get("final_position_error_m") is not None:
        e = report["final_position_error_m"]
        return max(-fall_penalty, 1.0 - e / 0.3), f"ret {e:.2f} m"
    speed_cmd, turn_cmd = commanded(report)
    if report.get("turn_dps") is not None and turn_cmd > 0:
        return min(report["turn_dps"] / turn_cmd, 1 + over_cap), f"{report['turn_dps']:.1f} dps"
    if report.get("speed_mps") is not None and speed_cmd > 0:
        return min(report["speed_mps"] / speed_cmd, 1 + over_cap), f"{report['speed_mps']:.3f} mps"
    return -fall_penalty, "no figure"


def evaluate(args, values, base_values, scratch, tag):
    path = os.path.join(scratch, f"{tag}.yaml")
    merged = dict(base_values)
    merged.update(values)
    write_yaml(path, merged)
    jobs = [(s, k) for s in args.scenarios for k in args.seeds]
    with cf.ThreadPoolExecutor(args.jobs) as ex:
        reports = list(ex.map(lambda j: run_one(args.build, path, j[0], j[1], scratch), jobs))
    scored = [score_run(r, args.fall_penalty, args.over_cap) for r in reports]
    total = sum(s for s, _ in scored) / len(scored)
    detail = " ".join(f"{j[0].replace('table2-', '')}/{j[1]}:{d}" for j, (_, d) in zip(jobs, scored))
    return total, detail, path


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release", help="build folder (rc3d-agent, simserver-lite)")
    ap.add_argument("--base", default=os.path.join(ROOT, "walk", "config", "simserver-lite.yaml"),
                    help="parameter file the search starts from")
    ap.add_argument("--scenarios", default=",".join(DEFAULT_SCENARIOS))
    ap.add_argument("--seeds", default="1")
    ap.add_argument("--iterations", type=int, default=40)
    ap.add_argument("--jobs", type=int, default=2, help="runs in parallel")
    ap.add_argument("--step", type=float, default=0.15, help="initial step, share of each range")
    ap.add_argument("--fall-penalty", type=float, default=3.0)
    ap.add_argument("--over-cap", type=float, default=0.1,
                    help="credit for a measured speed above the command, share")
    ap.add_argument("--space", nargs="*", default=[], metavar="KEY=LO:HI")
    ap.add_argument("--help-space", action="store_true")
    ap.add_argument("--rng-seed", type=int, default=1)
    ap.add_argument("--out", default="tuned-walk.yaml", help="best file found")
    args = ap.parse_args()
    space = dict(DEFAULT_SPACE)
    for s in args.space:
        k, r = s.split("=")
        lo, hi = (float(x) for x in r.split(":"))
        space[k] = (lo, hi)
    if args.help_space:
        for k, (lo, hi) in space.items():
            print(f"{k}={lo}:{hi}")
        return 0
    args.scenarios = args.scenarios.split(",")
    args.seeds = [int(x) for x in args.seeds.split(",")]
    args.base = os.path.abspath(args.base)
    rng = random.Random(args.rng_seed)
    base_values = read_flat_yaml(args.base)
    defaults = read_flat_yaml(os.path.join(ROOT, "walk", "config", "walk-defaults.yaml"))
    best = {}
    for k, (lo, hi) in space.items():
        v = base_values.get(k, defaults.get(k))
        best[k] = min(max(float(v), lo), hi) if v is not None else 0.5 * (lo + hi)
    scratch = tempfile.mkdtemp(prefix="rc3d-tune-")
    best_score, detail, _ = evaluate(args, best, base_values, scratch, "it0")
    print(f"start score {best_score:.3f}  {detail}", flush=True)
    step = args.step
    for it in range(1, args.iterations + 1):
        cand = {}
        for k, (lo, hi) in space.items():
            cand[k] = min(max(best[k] + rng.gauss(0, step * (hi - lo)), lo), hi)
        score, detail, _ = evaluate(args, cand, base_values, scratch, f"it{it}")
        mark = ""
        if score > best_score:
            best, best_score, mark = cand, score, " *"
            merged = dict(base_values)
            merged.update(best)
            write_yaml(args.out, merged, f"# walk/tools/tune.py best: score {best_score:.3f}\n"
                       f"# {detail}\n")
        else:
            step = max(0.03, step * 0.97)
        print(f"it {it:3d} score {score:.3f} best {best_score:.3f}{mark}  {detail}", flush=True)
        print("   " + " ".join(f"{k.split('.')[1]}={v:.4g}" for k, v in cand.items()), flush=True)
    shutil.rmtree(scratch, ignore_errors=True)
    print(f"best {best_score:.3f} -> {args.out}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
