#!/usr/bin/python3
"""./run experiment get-up: induced falls to the front and back, got up from.

Runs scenarios/files/get-up-{front,back}.yaml (six `fall` entries each, walking
at 0.2 m/s in between) in process (rc3d-episode) on several seeds and measures
every fall from the agent's log and the server's ground truth:

- fallen: the agent's fall detector reports the fall (fall_state 2);
- walking: the agent's motion is the walk again (log column `motion`);
- success: walking again before the next fall entry, and the ground-truth torso
  upright (above STAND_Z_M, tilt below STAND_TILT_DEG) for the whole second after;
- time to walking: fallen -> walking, s.

Writes results/get-up/ (or --results DIR): get_up.json (every fall) and table.md.
Standard library only.
"""
import argparse
import csv
import json
import math
import os
import statistics
import subprocess
import sys

ROOT = os.path.dirname(os.path.dirname(os.path.abspath(__file__)))
STAND_Z_M = 0.28  # walk stance: torso about 0.33 m up; a squat or kneel is below 0.25
STAND_TILT_DEG = 25.0
CHECK_S = 1.0


def parse_seeds(text):
    seeds = []
    for part in text.split(","):
        if "-" in part:
            a, b = part.split("-")
            seeds.extend(range(int(a), int(b) + 1))
        elif part:
            seeds.append(int(part))
    if not seeds:
        raise argparse.ArgumentTypeError("no seeds in " + repr(text))
    return seeds


def tilt_deg(row):
    qw, qx, qy = (float(row[k]) for k in ("torso_qw", "torso_qx", "torso_qy"))
    zz = 1 - 2 * (qx * qx + qy * qy)  # world z of the torso z axis
    return math.degrees(math.acos(max(-1.0, min(1.0, zz))))


def read_episode(out_dir):
    agent = list(csv.DictReader(open(os.path.join(out_dir, "agent.csv"))))
    truth = {}
    for r in csv.DictReader(open(os.path.join(out_dir, "server_log.csv"))):
        truth[round(float(r["time_s"]), 2)] = (float(r["torso_z"]), tilt_deg(r))
    rows = []
    for r in agent:
        t = float(r["t_s"])
        if t <= 0:
            continue
        gt = truth.get(round(float(r["server_time_s"]), 2))
        rows.append({"t_s": t, "fall_state": int(r["fall_state"]), "motion": r["motion"], "gt": gt})
    return rows


def measure_falls(rows, fall_times_s):
    """One record per `fall` entry of the scenario."""
    records = []
    for i, t_req in enumerate(fall_times_s):
        t_next = fall_times_s[i + 1] if i + 1 < len(fall_times_s) else math.inf
        window = [r for r in rows if t_req <= r["t_s"] < t_next]
        rec = {"fall_at_s": t_req, "fallen_s": None, "walking_s": None, "time_to_walking_s": None,
               "get_up_attempts": 0, "success": False, "reason": ""}
        fallen = next((r for r in window if r["fall_state"] == 2), None)
        if fallen is None:
            rec["reason"] = "the robot did not fall"
            records.append(rec)
            continue
        rec["fallen_s"] = fallen["t_s"]
        prev = None
        for r in window:
            if r["motion"].startswith("get_up") and r["motion"] != prev:
                rec["get_up_attempts"] += 1
            prev = r["motion"]
        walking = next((r for r in window if r["t_s"] > fallen["t_s"] and r["motion"] == "walk"),
                       None)
        if walking is None:
            rec["reason"] = "not walking again before the next fall entry"
            records.append(rec)
            continue
        rec["walking_s"] = walking["t_s"]
        rec["time_to_walking_s"] = round(walking["t_s"] - fallen["t_s"], 3)
        after = [r for r in window if walking["t_s"] <= r["t_s"] <= walking["t_s"] + CHECK_S]
        bad = [r for r in after if r["gt"] is None or r["gt"][0] < STAND_Z_M or r["gt"][1] > STAND_TILT_DEG]
        if bad or not after:
            rec["reason"] = "walking but not upright (ground truth) in the second after"
        else:
            rec["success"] = True
        records.append(rec)
    return records


def scenario_fall_times(build, scenario):
    tool = os.path.join(build, "scenarios", "rc3d-scenario")
    text = subprocess.run([tool, "json", scenario], check=True, capture_output=True, text=True).stdout
    scn = json.loads(text)
    return [e["t_s"] for e in scn["timeline"] if e["action"] == "fall"], scn


def run(args):
    episode = os.path.join(args.build, "optimize", "rc3d-episode")
    if not os.access(episode, os.X_OK):
        sys.exit(f"get-up: {episode} is missing: build first (./run build)")
    os.makedirs(args.results, exist_ok=True)
    report = {"robot_type": args.robot_type, "seeds": args.seeds, "directions": {}}
    for direction in ("front", "back"):
        scenario = f"get-up-{direction}"
        times, scn = scenario_fall_times(args.build, scenario)
        falls = []
        for seed in args.seeds:
            out = os.path.join(args.results, "episodes", f"{direction}-seed{seed}")
            cmd = [episode, "--scenario", scenario, "--seed", str(seed), "--out", out]
            if args.robot_type is not None:
                cmd += ["--type", str(args.robot_type)]
            proc = subprocess.run(cmd, capture_output=True, text=True)
            if not os.path.exists(os.path.join(out, "agent.csv")):
                sys.exit(f"get-up: {' '.join(cmd)} failed ({proc.returncode}): {proc.stderr[-400:]}")
            for rec in measure_falls(read_episode(out), times):
                rec["seed"] = seed
                falls.append(rec)
            ok = sum(r["success"] for r in falls)
            print(f"  {direction} seed {seed}: {ok}/{len(falls)} got up so far", flush=True)
        report["directions"][direction] = summarise(falls)
        report["directions"][direction]["falls"] = falls
    write(args.results, report)


def summarise(falls):
    ok = [r for r in falls if r["success"]]
    times = sorted(r["time_to_walking_s"] for r in ok)
    s = {"induced": len(falls), "fell": sum(r["fallen_s"] is not None for r in falls),
         "got_up": len(ok),
         "success_rate": round(len(ok) / len(falls), 4) if falls else None,
         "attempts_max": max((r["get_up_attempts"] for r in falls), default=0)}
    if times:
        s["time_to_walking_s"] = {"median": round(statistics.median(times), 3), "min": times[0],
                                  "max": times[-1]}
    return s


def write(results, report):
    with open(os.path.join(results, "get_up.json"), "w") as f:
        json.dump(report, f, indent=1)
    lines = [f"Robot type {report['robot_type'] if report['robot_type'] is not None else 0}, "
             f"seeds {report['seeds'][0]}-{report['seeds'][-1]}, in process (rc3d-episode)", "",
             "| from | induced falls | fell | got up and walking | success | median time fallen -> walking | range | most attempts |",
             "|---|---|---|---|---|---|---|---|"]
    for d, s in report["directions"].items():
        t = s.get("time_to_walking_s")
        lines.append(f"| {d} | {s['induced']} | {s['fell']} | {s['got_up']} | "
                     f"{100 * (s['success_rate'] or 0):.1f} % | "
                     f"{t['median'] if t else '-'} s | {t['min'] if t else '-'}-{t['max'] if t else '-'} s | "
                     f"{s['attempts_max']} |")
    text = "\n".join(lines) + "\n"
    with open(os.path.join(results, "table.md"), "w") as f:
        f.write(text)
    print(text)


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release", help="build folder (default build/release)")
    ap.add_argument("--results", default=os.path.join(ROOT, "results", "get-up"))
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("1-10"),
                    help="e.g. 1-10 or 1,4,7 (default 1-10: 60 falls per direction)")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=None)
    run(ap.parse_args())


if __name__ == "__main__":
    main()
