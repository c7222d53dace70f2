"""./run optimize kick: CMA-ES over the long kick's shape (the lifted kick's
LiftKickParams), episodes on Dask.

Every evaluation is one kick episode in process (rc3d.kick_episode: stand, the
ball where the candidate wants it, up to --ball-jitter-m off it per seed, the
kick asked for at 1 s, the ball rolls out). Per run, higher is better:

    travel along the heading, m - LATERAL_COST x |travel across it|, m
        - CONTACT_COST x time to contact, s

(so a ball kicked backwards or sideways scores below one left alone)

and 0 for a run that fell or never touched the ball. A candidate's fitness is the
mean over its seeds minus FALL_COST x the share of its runs that fell, so one
fall in three costs more than any distance gained.

Writes results/optimize/kick[-type<N>]/ every generation: history.csv (every
candidate: fitness, mean distance, direction sigma, falls, the values) and
best.txt (the best candidate as an rc3d-agent --kick-params file, with its
figures in the header). The search space is SPACE below (the KickParams keys
and their ranges; the rest keep their built-in values).
"""
import argparse
import csv
import os
import statistics
import sys
import tempfile
import time

from rc3d.paths import repo_path
from rc3d.optimize.key_values import key_values_text, read_key_values
from rc3d.optimize.space import decode, encode

LATERAL_COST = 1.0     # m per m across the heading (1 m at 6 m out: 9.5 deg)
CONTACT_COST = 0.5     # m per s
FALL_COST = 20.0       # m per share of runs fallen

# The lifted long kick's LiftKickParams keys (agent/include/rc3d/agent/kick_keyframes.hpp).
SPACE = {
    "shift_s": (0.2, 0.6), "shift_m": (0.03, 0.08), "shift_down_m": (-0.03, 0.02),
    "windup_s": (0.12, 0.45), "windup_back_m": (0.0, 0.15), "windup_up_m": (0.01, 0.08),
    "windup_toe_deg": (-30.0, 15.0), "swing_s": (0.04, 0.3),
    "contact_up_m": (-0.01, 0.06), "contact_toe_deg": (-20.0, 15.0),
    "follow_forward_m": (0.08, 0.2), "follow_up_m": (0.02, 0.18), "follow_toe_deg": (-20.0, 20.0),
    "swing_in_m": (-0.04, 0.04), "lean_deg": (-20.0, 15.0), "extend_m": (-0.02, 0.03),
    "retract_s": (0.15, 0.4), "lower_s": (0.15, 0.4), "unshift_s": (0.25, 0.6),
    "ball_forward_m": (0.08, 0.25), "ball_in_m": (-0.05, 0.05),
}


def params_text(values, header=""):
    """A lifted-kick parameter file: the `shape: lift` line, then the values."""
    return key_values_text(values, header + "shape: lift\n")


def evaluate(task):
    """Dask task: {build, values, seed, robot_type, candidate, ball_jitter_m} -> one run's
    figures."""
    from rc3d.experiments.kick import ball_jitter
    from rc3d.kick_episode import KickEpisodeError, run_kick
    with tempfile.TemporaryDirectory(prefix="rc3d-kick-opt-") as scratch:
        path = os.path.join(scratch, "kick.txt")
        with open(path, "w") as f:
            f.write(params_text(task["values"]))
        try:
            out = run_kick(task["build"], task["seed"], "right", robot_type=task["robot_type"],
                           kick_params=path, scratch=scratch,
                           ball_offset_m=ball_jitter(task["seed"], task["ball_jitter_m"]))
        except (KickEpisodeError, OSError) as e:
            out = {"fell": True, "distance_m": None, "direction_deg": None, "contact_s": None,
                   "error": str(e)}
    out["candidate"] = task["candidate"]
    return out


def run_score(r):
    if r["fell"] or r["distance_m"] is None or r["contact_s"] is None:
        return 0.0
    return r["forward_m"] - LATERAL_COST * abs(r["lateral_m"]) - CONTACT_COST * r["contact_s"]


def fitness(runs):
    share = sum(r["fell"] for r in runs) / len(runs)
    return statistics.fmean(run_score(r) for r in runs) - FALL_COST * share


def summary(runs):
    d = [r["distance_m"] for r in runs if r["distance_m"] is not None and not r["fell"]]
    a = [r["direction_deg"] for r in runs if r["direction_deg"] is not None and not r["fell"]]
    return {"distance_m": statistics.fmean(d) if d else 0.0,
            "direction_sigma_deg": statistics.pstdev(a) if len(a) > 1 else 0.0,
            "falls": sum(r["fell"] for r in runs)}


def write(directory, history, best):
    with open(os.path.join(directory, "history.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["generation", "candidate", "fitness", "distance_m", "direction_sigma_deg",
                    "falls"] + list(SPACE))
        for h in history:
            w.writerow([h["generation"], h["candidate"], f"{h['fitness']:.4f}",
                        f"{h['distance_m']:.3f}", f"{h['direction_sigma_deg']:.2f}", h["falls"]]
                       + [f"{h['values'][k]:.5g}" for k in SPACE])
    header = (f"# ./run optimize kick: best of {len(history)} candidates, generation "
              f"{best['generation']}\n# fitness {best['fitness']:.3f}: mean distance "
              f"{best['distance_m']:.2f} m, direction sigma {best['direction_sigma_deg']:.1f} deg, "
              f"{best['falls']} falls over its seeds\n")
    with open(os.path.join(directory, "best.txt"), "w") as f:
        f.write(params_text(best["values"], header))


def read_params(text):
    return read_key_values(text, skip=("shape",))


def start_values(build, robot_type, path):
    """The start point: the built-in long kick, with a --kick-params file's keys over it."""
    import subprocess
    from rc3d.kick_episode import episode_exe
    cmd = [episode_exe(build), "--print-kick-params"]
    if robot_type is not None:
        cmd += ["--type", str(robot_type)]
    values = read_params(subprocess.run(cmd, capture_output=True, text=True, check=True).stdout)
    if path:
        with open(path) as f:
            values.update(read_params(f.read()))
    return {k: min(max(values[k], lo), hi) for k, (lo, hi) in SPACE.items()}


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./run optimize kick", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--generations", type=int, default=20)
    ap.add_argument("--population", type=int, default=12)
    ap.add_argument("--seeds", type=int, default=3, help="episodes per candidate (seeds 1..N)")
    ap.add_argument("--ball-jitter-m", type=float, default=0.01,
                    help="each seed's ball lies up to this far off where the candidate wants "
                    "it, as in ./run experiment kick (default 0.01)")
    ap.add_argument("--sigma", type=float, default=0.15, help="initial step, share of each range")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=None)
    ap.add_argument("--params", help="start from this --kick-params file (default: built in)")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1)
    ap.add_argument("--scheduler", help="tcp://HOST:PORT of a Dask scheduler")
    ap.add_argument("--scheduler-timeout", type=float, default=30.0)
    ap.add_argument("--results", default=None)
    ap.add_argument("--cma-seed", type=int, default=1)
    args = ap.parse_args(argv)
    import numpy as np
    from cmaes import CMA
    from rc3d.optimize.workers import connect
    build = os.path.abspath(args.build)
    suffix = "" if args.robot_type in (None, 0) else f"-type{args.robot_type}"
    directory = args.results or repo_path("results", "optimize", "kick" + suffix)
    os.makedirs(directory, exist_ok=True)
    x0 = encode(SPACE, start_values(build, args.robot_type, args.params))
    opt = CMA(mean=np.array(x0), sigma=args.sigma, bounds=np.array([[0.0, 1.0]] * len(SPACE)),
              population_size=args.population, seed=args.cma_seed)
    client = connect(args)
    history, best, number, t0 = [], None, 0, time.time()
    try:
        for g in range(args.generations):
            xs = [opt.ask() for _ in range(opt.population_size)]
            tasks = []
            for i, x in enumerate(xs):
                for seed in range(1, args.seeds + 1):
                    tasks.append({"build": build, "values": decode(SPACE, x), "seed": seed,
                                  "robot_type": args.robot_type, "candidate": number + i,
                                  "ball_jitter_m": args.ball_jitter_m})
            runs = client.gather(client.map(evaluate, tasks, pure=False))
            told = []
            for i, x in enumerate(xs):
                mine = [r for r in runs if r["candidate"] == number + i]
                h = {"generation": g, "candidate": number + i, "values": decode(SPACE, x),
                     "fitness": fitness(mine), **summary(mine)}
                history.append(h)
                told.append((x, -h["fitness"]))
                if best is None or h["fitness"] > best["fitness"]:
                    best = h
            number += len(xs)
            opt.tell(told)
            write(directory, history, best)
            gen = [h["fitness"] for h in history if h["generation"] == g]
            print(f"generation {g + 1}/{args.generations}: best {best['fitness']:.2f} "
                  f"({best['distance_m']:.2f} m, sigma {best['direction_sigma_deg']:.1f} deg, "
                  f"{best['falls']} falls), generation best {max(gen):.2f}, median "
                  f"{statistics.median(gen):.2f}; {time.time() - t0:.0f} s", flush=True)
    finally:
        client.close()
    print(f"{directory}/best.txt ({len(history)} candidates x {args.seeds} seeds, "
          f"{time.time() - t0:.0f} s)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
