"""./run optimize MOTION: CMA-ES over the walk parameters, evaluations on Dask.

Each candidate is a walk parameter file (the base file plus the searched keys of
space.py) scored by objectives.py over several seeds; every episode is one
`rc3d-episode` run (the real agent and simserver-lite's cycle in one process) on a
Dask worker. Results in RESULTS/optimize/MOTION/ (MOTION-typeN for other robot
types): history.csv (every candidate), best.yaml (a walk parameter file),
fitness.png, checkpoint.pkl (each generation; --resume DIR continues from it
bit for bit), remeasure.json (the winner by the Table 2 protocol on seeds the
search never used).

(python3 -m rc3d.optimize with PYTHONPATH=python.)
"""

import argparse
import csv
import json
import math
import os
import pickle
import statistics
import sys
import time

import cmaes
import numpy as np
import yaml

from rc3d.optimize import evaluate, objectives, space
from rc3d.optimize.workers import connect
from rc3d.paths import REPO_ROOT, repo_path
from rc3d import seeds as seed_sets

CHECKPOINT = "checkpoint.pkl"
# Seeds the search never uses: the winner is re-measured on these (rc3d/seeds.py).
REMEASURE_SEEDS = tuple(seed_sets.REMEASURE[:10])
TABLE2_SCENARIO = {"forward": ["table2-forward"], "backward": ["table2-backward"],
                   "side": ["table2-side"], "diagonal": ["table2-diagonal"],
                   "turn": ["table2-turn"],
                   "omni": ["table2-forward", "table2-backward", "table2-side", "table2-turn"]}


class OptimizeError(Exception):
    pass


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="./run optimize", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("motion", choices=sorted(space.MOTION_KEYS))
    ap.add_argument("--robot-type", type=int, default=0, choices=range(5))
    ap.add_argument("--generations", type=int, default=40, help="total generations (default 40)")
    ap.add_argument("--population", type=int, default=12, help="candidates per generation")
    ap.add_argument("--seeds", type=int, default=3, help="seeds per candidate (1..N)")
    ap.add_argument("--walk-seconds", type=float, default=8.0,
                    help="walk time of one episode (omni: time per direction)")
    ap.add_argument("--sigma", type=float, default=0.15, help="initial CMA-ES step, [0, 1] units")
    ap.add_argument("--workers", type=int, default=os.cpu_count() or 1,
                    help="LocalCluster workers (default: one per core)")
    ap.add_argument("--scheduler", help="tcp://HOST:PORT of a running Dask scheduler "
                    "(its workers need this repository built at the same path; the package "
                    "is uploaded to them)")
    ap.add_argument("--scheduler-timeout", type=float, default=30.0, metavar="S",
                    help="how long to try to reach --scheduler (default 30 s)")
    ap.add_argument("--resume", metavar="DIR", help="continue the run whose checkpoint is in DIR")
    ap.add_argument("--params", help="base walk parameter file (default: the tuned set of "
                    "this robot type)")
    ap.add_argument("--results", default="results", help="results folder (default results/)")
    ap.add_argument("--build", default=repo_path("build", "release"))
    ap.add_argument("--remeasure-seeds", type=int, default=len(REMEASURE_SEEDS),
                    help="how many unseen seeds the winner is re-measured on (0 = none)")
    ap.add_argument("--finalists", type=int, default=5,
                    help="how many of the fittest candidates are re-measured (default 5)")
    ap.add_argument("--no-progress", action="store_true")
    args = ap.parse_args(argv)
    for name in ("generations", "population", "seeds"):
        if getattr(args, name) < 1:
            ap.error(f"--{name} must be at least 1")
    try:
        seed_sets.check_within(range(1, args.seeds + 1), seed_sets.TUNING, "--seeds (tuning)")
    except ValueError as e:
        ap.error(str(e))
    if args.population < 2:
        ap.error("--population must be at least 2 (CMA-ES)")
    if args.finalists < 1:
        ap.error("--finalists must be at least 1")
    if not 0 < args.sigma <= 1:
        ap.error("--sigma must be in (0, 1]")
    if args.walk_seconds < 2:
        ap.error("--walk-seconds must be at least 2")
    return args


def default_params(robot_type):
    typed = repo_path("walk", "config", f"type{robot_type}", "simserver-lite.yaml")
    return typed if os.path.exists(typed) else repo_path("walk", "config", "simserver-lite.yaml")


def out_dir(args):
    name = args.motion if args.robot_type == 0 else f"{args.motion}-type{args.robot_type}"
    return os.path.join(args.results, "optimize", name)


# ----------------------------------------------------------------- the run's state


def table2_top_speeds(motion, base):
    """Where the search starts its top speed: the command of the Table 2 scenario
    files (the fastest the shipped walk sustains), unless the base file sets it."""
    flat = space.flatten(base)
    start = {}
    for key, scenario, axis in (("planner.max_vx_mps", "table2-forward", "vx_mps"),
                                ("planner.max_vx_back_mps", "table2-backward", "vx_mps"),
                                ("planner.max_vy_mps", "table2-side", "vy_mps"),
                                ("planner.max_omega_radps", "table2-turn", "omega_dps")):
        if key in flat or key not in space.MOTION_KEYS[motion]:
            continue
        with open(repo_path("scenarios", "files", f"{scenario}.yaml")) as f:
            v = abs(float(yaml.safe_load(f)["timeline"][1].get(axis, 0.0)))
        start[key] = math.radians(v) if axis == "omega_dps" else v
    return start


def new_state(args):
    walk_csv = os.path.join(args.build, "walk", "rc3d-walk-csv")
    if not os.path.exists(walk_csv):
        raise OptimizeError(f"{walk_csv} not found: build first (./run build)")
    params_path = args.params or default_params(args.robot_type)
    try:
        base = space.load_tree(params_path)
    except (OSError, yaml.YAMLError) as e:
        raise OptimizeError(f"--params {params_path}: {e}")
    dump = space.dump_params(walk_csv)
    defaults = yaml.safe_load(dump)
    sp = space.Space(args.motion, space.param_spec_bounds(dump))
    start = {k: space.effective(base, defaults, k) for k in sp.keys}
    start.update(table2_top_speeds(args.motion, base))
    optimizer = cmaes.CMA(mean=np.array(sp.encode(start)), sigma=args.sigma,
                          bounds=np.array([[0.0, 1.0]] * len(sp)), seed=1,
                          population_size=args.population)
    return {"version": 1, "motion": args.motion, "robot_type": args.robot_type,
            "population": args.population, "seeds": list(range(1, args.seeds + 1)),
            "walk_seconds": args.walk_seconds, "params_path": params_path, "base": base,
            "defaults": defaults, "keys": sp.keys, "ranges": sp.ranges, "optimizer": optimizer,
            "generation": 0, "history": [], "best": None, "evaluations": 0, "wall_s": 0.0,
            "workers_seen": []}


def load_state(directory):
    path = os.path.join(directory, CHECKPOINT)
    try:
        with open(path, "rb") as f:
            state = pickle.load(f)
    except (OSError, pickle.UnpicklingError, EOFError) as e:
        raise OptimizeError(f"--resume {directory}: cannot read {CHECKPOINT}: {e}")
    if state.get("version") != 1:
        raise OptimizeError(f"--resume {directory}: unknown checkpoint version")
    return state


def save_state(state, directory):
    tmp = os.path.join(directory, CHECKPOINT + ".tmp")
    with open(tmp, "wb") as f:
        pickle.dump(state, f)
    os.replace(tmp, os.path.join(directory, CHECKPOINT))


# ----------------------------------------------------------------- candidates


def base_values(state):
    """{"section.key": value} of the base file over the engine defaults."""
    flat = space.flatten(state["defaults"])
    flat.update(space.flatten(state["base"]))
    return flat


def candidate_tree(state, values):
    return space.with_values(state["base"], {k: round(v, 6) for k, v in values.items()})


def candidate_tasks(state, build, number, values):
    cmds = objectives.commands(state["motion"], values, base_values(state))
    scen, windows = objectives.scenario_yaml(state["motion"], cmds, state["walk_seconds"],
                                             state["walk_seconds"])
    params_yaml = space.dump_tree(candidate_tree(state, values))
    return [{"build": build, "motion": state["motion"], "params_yaml": params_yaml,
             "scenario_yaml": scen, "windows": windows, "seed": seed,
             "robot_type": state["robot_type"], "candidate": number} for seed in state["seeds"]]


def main_speed(runs):
    vals = [next(iter(r["speeds"].values())) for r in runs if r["speeds"]]
    return statistics.mean(vals) if vals else None


# ----------------------------------------------------------------- outputs


def write_history(state, directory):
    keys = state["keys"]
    with open(os.path.join(directory, "history.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["generation", "candidate", "fitness", "runs_fallen", "speed", "sigma",
                    "evaluations", "wall_s"] + keys)
        for h in state["history"]:
            w.writerow([h["generation"], h["candidate"], f"{h['fitness']:.6f}", h["fallen"],
                        "" if h["speed"] is None else f"{h['speed']:.6f}", f"{h['sigma']:.6f}",
                        h["evaluations"], f"{h['wall_s']:.2f}"] + [f"{h['values'][k]:.6f}"
                                                                   for k in keys])


def shown_path(path):
    """A path inside the repository relative to it, any other as it is."""
    full = os.path.abspath(path)
    return os.path.relpath(full, REPO_ROOT) if full.startswith(REPO_ROOT + os.sep) else full


def best_header(state):
    b = state["best"]
    motion = state["motion"]
    lines = [f"Walk parameters optimized for '{motion}' (robot type {state['robot_type']}) by",
             f"./run optimize {motion}: CMA-ES, {state['generation']} generations x "
             f"{state['population']} candidates x {len(state['seeds'])} seeds = "
             f"{state['evaluations']} episodes, {state['wall_s'] / 60:.1f} min wall on "
             f"{len(state['workers_seen'])} Dask worker process(es) over the run.",
             f"Base: {shown_path(state['params_path'])}. Fitness {b['fitness']:.4f} "
             f"(objectives.py; generation {b['generation']}, candidate {b['candidate']}).",
             "Searched keys and their ranges:"]
    lines += [f"  {k}: [{lo:g}, {hi:g}]" for k, (lo, hi) in state["ranges"].items()]
    shipped = state.get("shipped")
    if shipped:
        keys = TOP_SPEED_KEYS[motion]
        lines.append("Re-measured by the Table 2 protocol on unseen seeds "
                     f"{shipped['seeds']}: " + "; ".join(
                         f"{n} median {s['median']} falls {sum(s['falls'])}"
                         for n, s in shipped["table2"].items()))
        src = shipped["from"]
        lines.append(f"Shipped: generation {src['generation']} candidate {src['candidate']} "
                     f"(fitness {src['fitness']:.4f}), the fastest finalist with no fall there.")
        if shipped["attempts"] > 1:
            lines.append("Top speed derated until no run fell: " + ", ".join(
                f"{k} {src['values'][k]:.4f} -> {shipped['values'][k]:.4f}" for k in keys))
        if not shipped["clean"]:
            lines.append(f"WARNING: still falls after {MAX_DERATES} derates.")
    return "\n".join(lines)


def write_best(state, directory):
    if not state["best"]:
        return
    shipped = state.get("shipped")
    values = shipped["values"] if shipped else state["best"]["values"]
    text = space.dump_tree(candidate_tree(state, values), best_header(state))
    with open(os.path.join(directory, "best.yaml"), "w") as f:
        f.write(text)


def write_plot(state, directory):
    import matplotlib
    matplotlib.use("Agg")
    import matplotlib.pyplot as plt
    gens = sorted({h["generation"] for h in state["history"]})
    if not gens:
        return
    best_gen, median_gen, best_so_far, run_best = [], [], [], -math.inf
    for g in gens:
        fits = [h["fitness"] for h in state["history"] if h["generation"] == g]
        best_gen.append(max(fits))
        median_gen.append(statistics.median(fits))
        run_best = max(run_best, max(fits))
        best_so_far.append(run_best)
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(gens, best_so_far, label="best so far", color="C3", lw=2)
    ax.plot(gens, best_gen, label="generation best", color="C0", marker=".")
    ax.plot(gens, median_gen, label="generation median", color="C7", ls="--")
    ax.set_xlabel("generation")
    ax.set_ylabel("fitness (higher is better; < -0.5 = a fall)")
    ax.set_title(f"./run optimize {state['motion']} (type {state['robot_type']})")
    ax.grid(alpha=0.3)
    ax.legend()
    fig.tight_layout()
    fig.savefig(os.path.join(directory, "fitness.png"), dpi=110)
    plt.close(fig)


# ----------------------------------------------------------------- Dask


def run_generation(client, state, build, progress):
    from distributed import as_completed
    opt = state["optimizer"]
    gen = state["generation"]
    # cmaes leaves its random generator out of pickles; a seed per generation makes
    # the samples a function of the checkpoint, so --resume continues bit for bit.
    opt.reseed_rng(1_000_003 + gen)
    units = [opt.ask() for _ in range(opt.population_size)]
    decoded = [space.decode(state["ranges"], x) for x in units]
    tasks = [t for i, v in enumerate(decoded) for t in candidate_tasks(state, build, i, v)]
    t0 = time.time()
    results = []
    for future in as_completed(client.map(evaluate.evaluate, tasks, pure=False)):
        results.append(future.result())
        if progress:
            progress.update(1)
    wall = time.time() - t0
    broken = [r for r in results if r.get("infra_error")]
    if broken:
        raise OptimizeError(f"{len(broken)} episode(s) of generation {gen} could not run "
                            f"({broken[0]['infra_error']})")
    fits = []
    for i, v in enumerate(decoded):
        runs = sorted((r for r in results if r["candidate"] == i), key=lambda r: r["seed"])
        fit = objectives.fitness(runs)
        fits.append(fit)
        state["evaluations"] += len(runs)
        entry = {"generation": gen, "candidate": i, "fitness": fit, "values": v,
                 "fallen": sum(r["fell"] for r in runs), "speed": main_speed(runs),
                 "sigma": float(getattr(opt, "_sigma", float("nan"))), "evaluations": state["evaluations"],
                 "wall_s": state["wall_s"] + wall}
        state["history"].append(entry)
        if state["best"] is None or fit > state["best"]["fitness"]:
            state["best"] = entry
    opt.tell([(x, -f) for x, f in zip(units, fits)])
    for r in results:
        if r["worker"] not in state["workers_seen"]:
            state["workers_seen"].append(r["worker"])
    state["wall_s"] += wall
    state["generation"] += 1
    return fits, len(results) / wall if wall > 0 else 0.0


# ----------------------------------------------------------------- re-measure


def table2_scenario_text(name, cmd):
    """The Table 2 scenario file with the walk vector replaced by `cmd`."""
    with open(repo_path("scenarios", "files", f"{name}.yaml")) as f:
        scn = yaml.safe_load(f)
    walk = scn["timeline"][1]
    for k in ("vx_mps", "vy_mps", "omega_dps"):
        walk.pop(k, None)
    walk.update({"vx_mps": round(cmd[0], 6), "vy_mps": round(cmd[1], 6),
                 "omega_dps": round(math.degrees(cmd[2]), 6)})
    scn["description"] = f"{scn['description']} (re-measure, command {cmd})"
    return yaml.safe_dump(scn, sort_keys=False)


TOP_SPEED_KEYS = {"forward": ["planner.max_vx_mps"], "backward": ["planner.max_vx_back_mps"],
                  "side": ["planner.max_vy_mps"],
                  "diagonal": ["planner.max_vx_mps", "planner.max_vy_mps"],
                  "turn": ["planner.max_omega_radps"],
                  "omni": ["planner.max_vx_mps", "planner.max_vx_back_mps", "planner.max_vy_mps",
                           "planner.max_omega_radps"]}
# A winner that falls on an unseen seed is slowed by this factor and re-measured.
DERATE = 0.985
MAX_DERATES = 8


def measure_table2(client, state, build, values, seeds):
    """One parameter set by the Table 2 protocol (22 s walk, 20 s window; 10 turns)."""
    cmds = objectives.commands(state["motion"], values, base_values(state))
    params_yaml = space.dump_tree(candidate_tree(state, values))
    tasks = []
    for name in TABLE2_SCENARIO[state["motion"]]:
        direction = name.split("-", 1)[1]
        cmd = cmds.get(direction) or next(iter(cmds.values()))
        for seed in seeds:
            tasks.append({"build": build, "scenario_yaml": table2_scenario_text(name, cmd),
                          "params_yaml": params_yaml, "seed": seed, "name": name,
                          "robot_type": state["robot_type"], "command": list(cmd)})
    reports = client.gather(client.map(evaluate.remeasure, tasks, pure=False))
    summary = {}
    for name in TABLE2_SCENARIO[state["motion"]]:
        runs = [r for r in reports if r["name"] == name]
        key = "turn_dps" if name == "table2-turn" else "speed_mps"
        vals = [r.get(key) for r in runs]
        summary[name] = {"seeds": list(seeds), "command": runs[0]["command"], key: vals,
                         "median": statistics.median(vals) if None not in vals else None,
                         "falls": [r.get("falls") for r in runs]}
    return summary


def finalists(state, count):
    """The `count` fittest upright candidates of the whole run, best first."""
    upright = [h for h in state["history"] if h["fallen"] == 0]
    return sorted(upright, key=lambda h: -h["fitness"])[:count] or [state["best"]]


def remeasure(client, state, build, directory, seeds, count):
    """The finalists (the fittest candidates) by the Table 2 protocol on seeds the
    search never used; the fastest (median) of those that fell on none of them is
    shipped in best.yaml. While every finalist falls somewhere, all their top
    speeds are derated by DERATE and measured again (remeasure.json has it all)."""
    keys = TOP_SPEED_KEYS[state["motion"]]
    entries = finalists(state, count)
    values = [dict(h["values"]) for h in entries]
    attempts, chosen = [], None
    for attempt in range(MAX_DERATES + 1):
        results = [measure_table2(client, state, build, v, seeds) for v in values]
        attempts.append([{"generation": h["generation"], "candidate": h["candidate"],
                          "fitness": h["fitness"], "top_speed": {k: v[k] for k in keys},
                          "table2": r} for h, v, r in zip(entries, values, results)])
        clean = [(i, r) for i, r in enumerate(results)
                 if all(f == 0 for t in r.values() for f in t["falls"])]
        if clean:
            score = lambda r: statistics.mean(t["median"] for t in r[1].values())  # noqa: E731
            chosen = max(clean, key=score)[0]
            break
        if attempt < MAX_DERATES:
            for v in values:
                for k in keys:
                    v[k] *= DERATE
    pick = chosen if chosen is not None else 0
    state["shipped"] = {"values": values[pick], "attempts": len(attempts),
                        "clean": chosen is not None, "seeds": list(seeds),
                        "from": {"generation": entries[pick]["generation"],
                                 "candidate": entries[pick]["candidate"],
                                 "fitness": entries[pick]["fitness"],
                                 "values": entries[pick]["values"]},
                        "table2": attempts[-1][pick]["table2"]}
    with open(os.path.join(directory, "remeasure.json"), "w") as f:
        json.dump({"seeds": list(seeds), "finalists": len(entries), "attempts": attempts,
                   "shipped": state["shipped"]}, f, indent=2)
    save_state(state, directory)
    write_best(state, directory)
    return state["shipped"]["table2"]


# ----------------------------------------------------------------- main


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        state = load_state(args.resume) if args.resume else new_state(args)
        if args.resume and (state["motion"], state["robot_type"]) != (args.motion,
                                                                        args.robot_type):
            raise OptimizeError(f"--resume {args.resume} holds a '{state['motion']}' run for "
                                f"robot type {state['robot_type']}, not '{args.motion}' type "
                                f"{args.robot_type}")
    except (OptimizeError, space.SpaceError) as e:
        print(f"optimize: {e}", file=sys.stderr)
        return 2
    directory = args.resume or out_dir(args)
    os.makedirs(directory, exist_ok=True)
    build = os.path.abspath(args.build)
    if not os.path.exists(os.path.join(build, "optimize", "rc3d-episode")):
        print(f"optimize: {build}/optimize/rc3d-episode not found: build first", file=sys.stderr)
        return 2
    try:
        client = connect(args)
    except (OSError, TimeoutError) as e:
        print(f"optimize: cannot reach the Dask scheduler {args.scheduler}: {e}", file=sys.stderr)
        return 2
    try:
        run_generations(client, state, args, build, directory)
        if args.remeasure_seeds > 0:
            seeds = REMEASURE_SEEDS[:args.remeasure_seeds]
            for name, s in remeasure(client, state, build, directory, seeds,
                                     args.finalists).items():
                key = "turn_dps" if name == "table2-turn" else "speed_mps"
                print(f"  {name} (command {s['command']}): {key} {s[key]} median {s['median']}"
                      f" falls {s['falls']} on unseen seeds {list(seeds)}")
            if state["shipped"]["attempts"] > 1:
                print(f"  top speed derated {state['shipped']['attempts'] - 1} time(s) by "
                      f"{DERATE} until no run fell")
    except OptimizeError as e:
        print(f"\noptimize: {e}; the last checkpoint is generation {state['generation']}: "
              f"continue with --resume {directory}", file=sys.stderr)
        return 1
    finally:
        client.close()
    return 0


def run_generations(client, state, args, build, directory):
    per_gen = state["population"] * len(state["seeds"])
    progress = None
    if not args.no_progress:
        from tqdm import tqdm
        progress = tqdm(total=args.generations * per_gen, initial=state["generation"] * per_gen,
                        unit="ep", dynamic_ncols=True, desc=f"optimize {state['motion']}")
    try:
        while state["generation"] < args.generations:
            fits, rate = run_generation(client, state, build, progress)
            save_state(state, directory)
            write_history(state, directory)
            write_best(state, directory)
            write_plot(state, directory)
            line = (f"gen {state['generation']}/{args.generations} "
                    f"best {state['best']['fitness']:.4f} gen-best {max(fits):.4f} "
                    f"median {statistics.median(fits):.4f} {rate:.1f} ep/s")
            if progress:
                progress.set_postfix_str(line)
            else:
                print(line, flush=True)
    finally:
        if progress:
            progress.close()
    print(f"optimize: {state['evaluations']} episodes in {state['wall_s']:.0f} s on "
          f"{len(state['workers_seen'])} worker(s); best fitness "
          f"{state['best']['fitness']:.4f} -> {os.path.join(directory, 'best.yaml')}")


if __name__ == "__main__":
    sys.exit(main())
