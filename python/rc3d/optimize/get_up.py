"""./run optimize get-up: CMA-ES over the get-up's shape (GetUpParams), episodes on Dask.

Every evaluation is one get-up episode in process (rc3d-episode with the
candidate as --get-up-params): scenarios/files/get-up-{front,back}.yaml cut to
their first --falls `fall` entries, FALL_SPACING_S apart (the bundled files put
10 s between falls, room for a second attempt that this objective scores as a
failure anyway), measured fall by fall as `./run experiment get-up` does
(rc3d.experiments.get_up.measure_falls). Per fall, lower is better:

    fallen -> walking, s          got up at the first attempt and up for the second after
    FAIL_COST_S                   anything else (a second attempt, down again, never up)

A candidate's cost is the mean over its falls (both directions, every seed), so
one failure in 16 falls costs more than 0.4 s on every one of them.

Seeds: TUNING seeds only (rc3d/seeds.py), --seeds FIRST-LAST (default 11-12: the
hand-set get-up was chosen on 1-8 and measured on 1-10, so these are new to it).

Writes results/optimize/get-up[-type<N>]/ every generation: history.csv (every
candidate: cost, falls got up at the first attempt, median fallen -> walking, the
values) and best.txt (the best candidate as an rc3d-agent --get-up-params file,
its figures in the header). At the end the --finalists best are run again on the
bundled scenarios on --remeasure-seeds REMEASURE seeds (remeasure.csv): the best
there is the pick written to best.txt (the tuning figures flatter the candidate
that was lucky on its few falls). The search space is SPACE below (GetUpParams keys and
their ranges; the other keys keep the robot type's built-in values).
"""
import argparse
import csv
import os
import statistics
import subprocess
import sys
import tempfile
import time
import types

import yaml

from rc3d.optimize.key_values import key_values_text as params_text, read_key_values as read_params
from rc3d.optimize.space import decode, encode
from rc3d.paths import repo_path
from rc3d.seeds import REMEASURE, TUNING, check_within, parse_seeds

FAIL_COST_S = 10.0
FALL_SPACING_S = 7.0
FIRST_FALL_S = 3.0

# Durations (s), hold maxima (s) and key angles (deg) of the fold, the V and the rise.
SPACE = {
    "settle_min_s": (0.1, 0.6),
    "front_fold_s": (0.2, 0.6), "front_open_s": (0.12, 0.45), "front_sit_s": (0.2, 0.6),
    "front_sit_arms_deg": (-60.0, -10.0), "front_sit_hold_s": (0.0, 1.0),
    "back_lift_s": (0.12, 0.4), "back_tuck_s": (0.12, 0.4), "back_push_s": (0.15, 0.5),
    "back_push_arms_deg": (10.0, 70.0), "back_sit_s": (0.2, 0.6),
    "back_sit_arms_deg": (-60.0, -10.0), "back_sit_hold_s": (0.0, 1.0),
    "squat_s": (0.35, 1.0), "squat_arms_deg": (-40.0, 20.0), "squat_hip_deg": (80.0, 110.0),
    "squat_ankle_deg": (55.0, 80.0), "squat_hold_s": (0.0, 1.0),
    "half_s": (0.25, 0.7), "half_hip_deg": (40.0, 75.0), "half_knee_deg": (-120.0, -85.0),
    "half_ankle_deg": (40.0, 70.0), "stand_s": (0.15, 0.45), "stand_hold_s": (0.0, 1.0),
}


def bundled_scenario(direction):
    with open(repo_path("scenarios", "files", f"get-up-{direction}.yaml")) as f:
        return yaml.safe_load(f)


def short_scenario(direction, falls):
    """The bundled get-up scenario of `direction` with its first `falls` falls,
    FALL_SPACING_S apart, as YAML text, and the fall times; falls None: the
    bundled scenario itself (six falls 10 s apart, as ./run experiment get-up)."""
    scn = bundled_scenario(direction)
    if falls is None:
        return (yaml.safe_dump(scn, sort_keys=False),
                [e["t_s"] for e in scn["timeline"] if e.get("action") == "fall"])
    fall = next(e for e in scn["timeline"] if e.get("action") == "fall")
    times = [FIRST_FALL_S + i * FALL_SPACING_S for i in range(falls)]
    scn["timeline"] = ([e for e in scn["timeline"] if e["t_s"] < FIRST_FALL_S]
                       + [{**fall, "t_s": t} for t in times])
    scn["duration_s"] = times[-1] + FALL_SPACING_S
    scn["description"] = f"{falls} induced falls to the {direction}, {FALL_SPACING_S:g} s apart"
    return yaml.safe_dump(scn, sort_keys=False), times


def fall_cost_s(rec):
    if rec["success"] and rec["get_up_attempts"] == 1 and not rec["fell_again"]:
        return rec["time_to_walking_s"]
    return FAIL_COST_S


def evaluate(task):
    """Dask task: {build, values, direction, seed, falls, robot_type, candidate} -> the
    fall records of one episode (rc3d.experiments.get_up.measure_fall), or an error."""
    from rc3d.experiments.get_up import ExperimentError, measure_falls, run_in_process
    out = {"candidate": task["candidate"], "direction": task["direction"],
           "seed": task["seed"], "falls": [], "error": ""}
    with tempfile.TemporaryDirectory(prefix="rc3d-get-up-opt-") as scratch:
        params = os.path.join(scratch, "get_up.txt")
        with open(params, "w") as f:
            f.write(params_text(task["values"]))
        text, times = short_scenario(task["direction"], task["falls"])
        scenario = os.path.join(scratch, "scenario.yaml")
        with open(scenario, "w") as f:
            f.write(text)
        args = types.SimpleNamespace(build=task["build"], robot_type=task["robot_type"],
                                     get_up_params=params)
        try:
            rows = run_in_process(args, scenario, task["seed"], os.path.join(scratch, "run"))
            out["falls"] = measure_falls(rows, times)
        except (ExperimentError, OSError, ValueError, KeyError) as e:
            out["error"] = str(e)[-300:]
    if not out["falls"]:  # no episode: every fall failed
        out["falls"] = [{"success": False, "get_up_attempts": 0, "fell_again": False,
                         "time_to_walking_s": None}] * len(times)
    return out


def summary(falls):
    first = [r for r in falls if fall_cost_s(r) < FAIL_COST_S]
    times = [r["time_to_walking_s"] for r in first]
    return {"cost_s": statistics.fmean(fall_cost_s(r) for r in falls),
            "first_attempt": len(first), "falls": len(falls),
            "median_walking_s": round(statistics.median(times), 3) if times else None,
            "max_walking_s": max(times) if times else None}


FIGURES = ("cost_s", "first_attempt", "falls", "median_walking_s", "max_walking_s")


def write_table(path, columns, entries):
    """One CSV row per entry: its `columns`, then the searched values."""
    with open(path, "w", newline="") as f:
        csv.writer(f).writerows(
            [list(columns) + list(SPACE)]
            + [[h[c] for c in columns] + [f"{h['values'][k]:.5g}" for k in SPACE]
               for h in entries])


def write(directory, history, best):
    write_table(os.path.join(directory, "history.csv"), ("generation", "candidate") + FIGURES,
                history)
    header = (f"# ./run optimize get-up: candidate {best['candidate']} of {len(history)}, "
              f"generation {best['generation']}\n# cost {best['cost_s']:.3f} s: "
              f"{best['first_attempt']}/{best['falls']} falls got up at the first attempt, "
              f"fallen -> walking median {best['median_walking_s']} s (max "
              f"{best['max_walking_s']} s)\n")
    with open(os.path.join(directory, "best.txt"), "w") as f:
        f.write(params_text(best["values"], header))


def remeasure(client, args, build, history, directory):
    """The args.finalists best distinct candidates again on the bundled scenarios
    (six falls each way) on the first args.remeasure_seeds REMEASURE seeds; the
    lowest cost there is the run's pick. Writes remeasure.csv and best.txt (the
    pick); returns the pick's history entry with its remeasured figures."""
    finalists, seen = [], set()
    for h in sorted(history, key=lambda h: h["cost_s"]):
        key = tuple(round(h["values"][k], 4) for k in SPACE)
        if key not in seen:
            seen.add(key)
            finalists.append(h)
        if len(finalists) == args.finalists:
            break
    seeds = list(REMEASURE)[:args.remeasure_seeds]
    tasks = [{"build": build, "values": h["values"], "direction": d, "seed": seed,
              "falls": None, "robot_type": args.robot_type, "candidate": h["candidate"]}
             for h in finalists for d in ("front", "back") for seed in seeds]
    runs = client.gather(client.map(evaluate, tasks, pure=False))
    rows = []
    for h in finalists:
        falls = [f for r in runs if r["candidate"] == h["candidate"] for f in r["falls"]]
        rows.append({**h, "tuning_cost_s": h["cost_s"], **summary(falls)})
    write_table(os.path.join(directory, "remeasure.csv"),
                ("candidate", "tuning_cost_s") + FIGURES, rows)
    pick = min(rows, key=lambda r: r["cost_s"])
    pick["generation"] = f"{pick['generation']}, remeasured on seeds {seeds[0]}-{seeds[-1]}"
    write(directory, history, pick)
    return pick


def start_values(build, robot_type, path):
    """The start point: the type's built-in get-up, with a --get-up-params file's keys over it."""
    cmd = [os.path.join(build, "optimize", "rc3d-episode"), "--print-get-up-params",
           "--type", str(robot_type or 0)]
    texts = [subprocess.run(cmd, capture_output=True, text=True, check=True).stdout]
    if path:
        with open(path) as f:
            texts.append(f.read())
    return read_params("\n".join(texts))  # a later line of a key wins


def candidate_tasks(args, build, base, xs, number):
    tasks = []
    for i, x in enumerate(xs):
        values = {**base, **decode(SPACE, x)}
        for direction in ("front", "back"):
            for seed in args.seeds:
                tasks.append({"build": build, "values": values, "direction": direction,
                              "seed": seed, "falls": args.falls, "robot_type": args.robot_type,
                              "candidate": number + i})
    return tasks


def generation_entries(runs, xs, number, generation, base):
    """One history entry per candidate of a generation (numbered from `number`):
    its values and the summary of its falls over every run."""
    entries = []
    for i, x in enumerate(xs):
        falls = [f for r in runs if r["candidate"] == number + i for f in r["falls"]]
        entries.append({"generation": generation, "candidate": number + i,
                        "values": {**base, **decode(SPACE, x)}, **summary(falls)})
    return entries


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="./run optimize get-up", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--generations", type=int, default=20)
    ap.add_argument("--population", type=int, default=12)
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("11-12"),
                    help="tuning seeds, each direction (default 11-12)")
    ap.add_argument("--falls", type=int, default=4, help="falls per episode (default 4)")
    ap.add_argument("--sigma", type=float, default=0.15, help="initial step, share of each range")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=None)
    ap.add_argument("--params", help="start from this --get-up-params file (default: built in)")
    ap.add_argument("--workers", type=int, default=1)
    ap.add_argument("--scheduler", help="tcp://HOST:PORT of a Dask scheduler")
    ap.add_argument("--scheduler-timeout", type=float, default=30.0)
    ap.add_argument("--results", default=None)
    ap.add_argument("--cma-seed", type=int, default=1)
    ap.add_argument("--finalists", type=int, default=5,
                    help="the best this many candidates are re-measured (default 5)")
    ap.add_argument("--remeasure-seeds", type=int, default=5,
                    help="on this many REMEASURE seeds, six falls each way (default 5; 0: none)")
    args = ap.parse_args(argv)
    try:
        check_within(args.seeds, TUNING, "get-up tuning")
    except ValueError as e:
        ap.error(str(e))
    if args.falls < 1:
        ap.error("--falls must be at least 1")
    return args


def main(argv=None):
    args = parse_args(argv)
    import numpy as np
    from cmaes import CMA
    from rc3d.optimize.workers import connect
    build = os.path.abspath(args.build)
    suffix = "" if args.robot_type in (None, 0) else f"-type{args.robot_type}"
    directory = args.results or repo_path("results", "optimize", "get-up" + suffix)
    os.makedirs(directory, exist_ok=True)
    base = start_values(build, args.robot_type, args.params)
    opt = CMA(mean=np.array(encode(SPACE, base)), sigma=args.sigma,
              bounds=np.array([[0.0, 1.0]] * len(SPACE)), population_size=args.population,
              seed=args.cma_seed)
    history, number, t0 = [], 0, time.time()
    with connect(args) as client:
        for g in range(args.generations):
            xs = [opt.ask() for _ in range(opt.population_size)]
            runs = client.gather(client.map(evaluate, candidate_tasks(args, build, base, xs,
                                                                      number), pure=False))
            entries = generation_entries(runs, xs, number, g, base)
            opt.tell([(x, h["cost_s"]) for x, h in zip(xs, entries)])
            history += entries
            number += len(xs)
            best = min(history, key=lambda h: h["cost_s"])
            write(directory, history, best)
            gen = [h["cost_s"] for h in entries]
            print(f"generation {g + 1}/{args.generations}: best {best['cost_s']:.3f} s "
                  f"({best['first_attempt']}/{best['falls']} first attempts, median "
                  f"{best['median_walking_s']} s), generation best {min(gen):.3f} s, median "
                  f"{statistics.median(gen):.3f} s; {time.time() - t0:.0f} s", flush=True)
        if args.remeasure_seeds > 0:
            best = remeasure(client, args, build, history, directory)
    print(f"{directory}/best.txt: candidate {best['candidate']} of {len(history)} (seeds "
          f"{args.seeds}), cost {best['cost_s']:.3f} s, {best['first_attempt']}/{best['falls']} "
          f"first attempts, median {best['median_walking_s']} s; {time.time() - t0:.0f} s")
    return 0


if __name__ == "__main__":
    sys.exit(main())
