"""./run experiment get-up: induced falls to the front and back, got up from.

Runs scenarios/files/get-up-{front,back}.yaml (six `fall` entries each, 10 s
apart, walking at 0.2 m/s in between) in process (rc3d-episode) on several seeds
and measures every induced fall from the agent's log and the server's ground
truth:

- fallen: the agent's fall detector reports the fall (fall_state turns 2) after
  the `fall` entry starts;
- standing: the ground-truth torso is up (above STAND_Z_M, tilt below
  STAND_TILT_DEG) again, the first time after fallen;
- walking: the agent's motion is the walk again (log column `motion`);
- success: walking again before the next `fall` entry, and the ground-truth
  torso up for the whole CHECK_S after that;
- times fallen -> standing and fallen -> walking, s, and the get-up itself (the
  first get-up keyframe to walking), s, the figure UT Austin Villa's get-up
  times compare with.

Prints one line per fall, writes results/get-up/ (or --results DIR): get_up.json
(every fall) and table.md. Standard library only.
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys

from rc3d.paths import module_command, python_env, repo_path
from rc3d.runner.errors import RunnerError
from rc3d.runner.localisation import CYCLE_S
from rc3d.runner.processes import load_scenario
from rc3d.seeds import parse_seeds

STAND_Z_M = 0.28  # walk stance: torso about 0.33 m up; a squat or kneel is below 0.25
STAND_TILT_DEG = 25.0
CHECK_S = 1.0


class ExperimentError(Exception):
    """A run that cannot go on, with the reason for the user."""


def tilt_deg(row):
    qw, qx, qy = (float(row[k]) for k in ("torso_qw", "torso_qx", "torso_qy"))
    zz = 1 - 2 * (qx * qx + qy * qy)  # world z of the torso z axis
    return math.degrees(math.acos(max(-1.0, min(1.0, zz))))


def read_episode(out_dir):
    """Agent log rows (t_s > 0) with the ground truth of the same cycle: (torso z, tilt)."""
    with open(os.path.join(out_dir, "server_log.csv")) as f:
        truth = {round(float(r["time_s"]), 2): (float(r["torso_z"]), tilt_deg(r))
                 for r in csv.DictReader(f)}
    rows = []
    with open(os.path.join(out_dir, "agent.csv")) as f:
        for r in csv.DictReader(f):
            t = float(r["t_s"])
            if t > 0:
                rows.append({"t_s": t, "fall_state": int(r["fall_state"]), "motion": r["motion"],
                             "gt": truth.get(round(float(r["server_time_s"]), 2))})
    return rows


def read_server_run(out_dir):
    """The same rows from a run against another server (rc3d.runner): the truth
    is the monitor's scene graph (every other cycle, time since PlayOn), paired
    with the agent's row of the same or a neighbouring cycle."""
    truth = {}
    with open(os.path.join(out_dir, "scene_graph.csv")) as f:
        for r in csv.DictReader(f):
            if r.get("tilt_deg") not in (None, ""):
                truth[round(float(r["t_s"]) / CYCLE_S)] = (float(r["torso_z_m"]),
                                                           float(r["tilt_deg"]))
    rows = []
    with open(os.path.join(out_dir, "agent.csv")) as f:
        for r in csv.DictReader(f):
            t = float(r["t_s"])
            if t > 0:
                k = round(t / CYCLE_S)
                gt = next((truth[j] for j in (k, k - 1, k + 1) if j in truth), None)
                rows.append({"t_s": t, "fall_state": int(r["fall_state"]), "motion": r["motion"],
                             "gt": gt})
    return rows


def is_up(row):
    return row["gt"] is not None and row["gt"][0] >= STAND_Z_M and row["gt"][1] <= STAND_TILT_DEG


def measure_fall(window):
    """The record of one `fall` entry from the rows until the next one."""
    rec = {"fallen_s": None, "standing_s": None, "walking_s": None, "time_to_standing_s": None,
           "time_to_walking_s": None, "get_up_s": None, "get_up_attempts": 0,
           "fell_again": False, "success": False, "reason": ""}
    if not window or window[0]["fall_state"] == 2:
        rec["reason"] = "already down when the fall entry started"
        return rec
    fallen = next((r for r in window if r["fall_state"] == 2), None)
    if fallen is None:
        rec["reason"] = "the robot did not fall"
        return rec
    rec["fallen_s"] = fallen["t_s"]
    after = [r for r in window if r["t_s"] >= fallen["t_s"]]
    prev, first_get_up = None, None
    for r in after:
        if r["motion"].startswith("get_up") and r["motion"] != prev:
            rec["get_up_attempts"] += 1
            first_get_up = first_get_up or r
        prev = r["motion"]
    standing = next((r for r in after if is_up(r)), None)
    if standing is not None:
        rec["standing_s"] = standing["t_s"]
        rec["time_to_standing_s"] = round(standing["t_s"] - fallen["t_s"], 3)
    walking = next((r for r in after if r["motion"] == "walk"), None)
    if walking is None:
        rec["reason"] = "not walking again before the next fall entry"
        return rec
    rec["walking_s"] = walking["t_s"]
    rec["time_to_walking_s"] = round(walking["t_s"] - fallen["t_s"], 3)
    if first_get_up is not None:
        rec["get_up_s"] = round(walking["t_s"] - first_get_up["t_s"], 3)
    walked = [r for r in after if r["t_s"] >= walking["t_s"]]
    # A row without a truth sample (after the run, or a gap) is not a fall.
    rec["fell_again"] = any(r["gt"] is not None and not is_up(r) for r in walked)
    check = [r for r in walked if r["t_s"] <= walking["t_s"] + CHECK_S]
    if len(check) < int(CHECK_S / CYCLE_S) - 1 or not all(is_up(r) for r in check):
        rec["reason"] = "walking but not up (ground truth) for the second after"
    else:
        rec["success"] = True
    return rec


def measure_falls(rows, fall_times_s):
    """One record per `fall` entry of the scenario."""
    records = []
    for i, t_req in enumerate(fall_times_s):
        t_next = fall_times_s[i + 1] if i + 1 < len(fall_times_s) else math.inf
        rec = measure_fall([r for r in rows if t_req <= r["t_s"] < t_next])
        rec["fall_at_s"] = t_req
        records.append(rec)
    return records


def scenario_fall_times(build, scenario):
    """The times of the scenario's `fall` entries, and the scenario."""
    scn = load_scenario(build, scenario)
    return [e["t_s"] for e in scn["timeline"] if e["action"] == "fall"], scn


def run_in_process(args, scenario, seed, out):
    """One episode in process (rc3d-episode); the rows of read_episode."""
    episode = os.path.join(args.build, "optimize", "rc3d-episode")
    cmd = [episode, "--scenario", scenario, "--seed", str(seed), "--out", out]
    if args.robot_type is not None:
        cmd += ["--type", str(args.robot_type)]
    if getattr(args, "get_up_params", None):
        cmd += ["--get-up-params", args.get_up_params]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if not os.path.exists(os.path.join(out, "agent.csv")):
        raise ExperimentError(f"{' '.join(cmd)} failed ({proc.returncode}): {proc.stderr[-400:]}")
    return read_episode(out)


def run_on_server(args, scenario, out):
    """One run against --server through the scenario runner (it resets the game)."""
    cmd = module_command("rc3d.runner", "--build", args.build, "--results", out, "--no-plots",
                         "--quiet", "--server", args.server, "--monitor-port", args.monitor_port,
                         scenario)
    proc = subprocess.run(cmd, capture_output=True, text=True, env=python_env())
    run_dir = os.path.join(out, scenario)
    if not os.path.exists(os.path.join(run_dir, "scene_graph.csv")):
        raise ExperimentError(f"{' '.join(cmd)} failed ({proc.returncode}): "
                              f"{(proc.stderr or proc.stdout)[-400:]}")
    return read_server_run(run_dir)


def run(args):
    episode = os.path.join(args.build, "optimize", "rc3d-episode")
    if not args.server and not os.access(episode, os.X_OK):
        raise ExperimentError(f"{episode} is missing: build first (./run build)")
    os.makedirs(args.results, exist_ok=True)
    report = {"robot_type": args.robot_type, "seeds": args.seeds, "directions": {},
              "get_up_params": args.get_up_params,
              "where": (f"{args.server}, {len(args.seeds)} runs per direction in a row"
                        if args.server else "in process (rc3d-episode)")}
    for direction in ("front", "back"):
        scenario = f"get-up-{direction}"
        times, scn = scenario_fall_times(args.build, scenario)
        falls = []
        for seed in args.seeds:
            out = os.path.join(args.results, "episodes", f"{direction}-seed{seed}")
            rows = (run_on_server(args, scenario, out) if args.server
                    else run_in_process(args, scenario, seed, out))
            for rec in measure_falls(rows, times):
                rec["seed"] = seed
                falls.append(rec)
                print(describe(direction, rec, "run" if args.server else "seed"), flush=True)
        report["directions"][direction] = summarise(falls)
        report["directions"][direction]["falls"] = falls
    write(args.results, report)


def describe(direction, rec, word="seed"):
    def t(key):
        return f"{rec[key]:.2f} s" if rec[key] is not None else "-"
    what = "got up" if rec["success"] else "FAILED: " + rec["reason"]
    return (f"  {direction:5s} {word} {rec['seed']:2d} fall at {rec['fall_at_s']:4.0f} s: {what}; "
            f"fallen -> standing {t('time_to_standing_s')}, -> walking {t('time_to_walking_s')}, "
            f"get-up {t('get_up_s')}, attempts {rec['get_up_attempts']}"
            + (", fell again later" if rec["fell_again"] else ""))


def median_max(values):
    values = sorted(v for v in values if v is not None)
    if not values:
        return None
    return {"median": round(statistics.median(values), 3), "min": values[0], "max": values[-1]}


def summarise(falls):
    ok = [r for r in falls if r["success"]]
    return {"induced": len(falls), "fell": sum(r["fallen_s"] is not None for r in falls),
            "got_up": len(ok),
            "success_rate": round(len(ok) / len(falls), 4) if falls else None,
            "first_attempt": sum(r["success"] and r["get_up_attempts"] == 1 for r in falls),
            "attempts_max": max((r["get_up_attempts"] for r in falls), default=0),
            "fell_again": sum(r["fell_again"] for r in ok),
            "time_to_standing_s": median_max(r["time_to_standing_s"] for r in ok),
            "time_to_walking_s": median_max(r["time_to_walking_s"] for r in ok),
            "get_up_s": median_max(r["get_up_s"] for r in ok)}


def write(results, report):
    with open(os.path.join(results, "get_up.json"), "w") as f:
        json.dump(report, f, indent=1)
    seeds = report["seeds"]
    lines = [f"Robot type {report['robot_type'] if report['robot_type'] is not None else 0}, "
             f"{'runs' if 'runs' in report['where'] else 'seeds'} {seeds[0]}-{seeds[-1]} "
             f"({len(seeds)} x 6 falls), {report['where']}", "",
             "| from | got up and walking | first attempt | fallen -> standing, median (max) | "
             "fallen -> walking, median (max) | get-up motion to walking, median (max) | "
             "fell again later |",
             "|---|---|---|---|---|---|---|"]

    def span(t):
        return f"{t['median']:.2f} s ({t['max']:.2f} s)" if t else "-"

    for d, s in report["directions"].items():
        lines.append(f"| {d} | {s['got_up']}/{s['induced']} ({100 * (s['success_rate'] or 0):.1f} %) | "
                     f"{s['first_attempt']}/{s['induced']} | {span(s['time_to_standing_s'])} | "
                     f"{span(s['time_to_walking_s'])} | {span(s['get_up_s'])} | {s['fell_again']} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(results, "table.md"), "w") as f:
        f.write(text)
    print(text)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./run experiment get-up", description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release", help="build folder (default build/release)")
    ap.add_argument("--results", default=repo_path("results", "get-up"))
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("1-10"),
                    help="e.g. 1-10 or 1,4,7 (default 1-10: 60 falls per direction)")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=None)
    ap.add_argument("--get-up-params", help="both get-ups with this shape (rc3d-agent "
                    "--get-up-params; in process only)")
    ap.add_argument("--server", help="HOST:PORT of a running server (e.g. a stock rcssserver3d): "
                    "the runs go to it one after another, the truth is its scene graph")
    ap.add_argument("--monitor-port", type=int, default=3200, help="its monitor port (default 3200)")
    ap.add_argument("--runs", type=int, default=5, help="with --server: runs per direction (default 5)")
    args = ap.parse_args(argv)
    if args.get_up_params:
        args.get_up_params = os.path.abspath(args.get_up_params)
    if args.server:
        if args.runs < 1:
            ap.error("--runs must be at least 1")
        if args.robot_type is not None:
            ap.error("--robot-type: the scenario's type is used against --server")
        if args.get_up_params:
            ap.error("--get-up-params: in process only")
        args.seeds = list(range(1, args.runs + 1))  # run numbers: the server has its own seed
    try:
        run(args)
    except (ExperimentError, RunnerError) as e:
        print(f"get-up: {e}", file=sys.stderr)
        return 1
    return 0


if __name__ == "__main__":
    sys.exit(main())
