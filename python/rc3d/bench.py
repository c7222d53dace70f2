"""./run bench: the Table 2 set on simserver-lite, a comparison table, results/bench/.

(python3 -m rc3d.bench with PYTHONPATH=python.)"""

import argparse
import json
import math
import os
import statistics
import sys

from rc3d.paths import repo_path
from rc3d.runner.episode import run_episode
from rc3d.runner.errors import RunnerError
from rc3d.runner.report import print_report
from rc3d.runner.sockets import run_scenario
from rc3d import seeds as seed_sets
from rc3d.held_out import held_out_text, run_held_out
from rc3d.seeds import parse_seeds, seeds_text

# the paper's Table 2 (Shafii et al.) (RoboCup 2012 final round); None = not reported.
TABLE2 = [
    # motion, scenario, metric, unit, paper, UT Austin Villa, RoboCanes, Bold Hearts, magma
    ("Forward walk", "table2-forward", "speed_mps", "m/s", 0.66, 0.7, 0.69, 0.59, 0.54),
    ("Backward walk", "table2-backward", "speed_mps", "m/s", 0.59, None, 0.61, 0.47, 0.48),
    ("Side walk", "table2-side", "speed_mps", "m/s", 0.51, None, 0.47, 0.42, None),
    ("Diagonal walk (45 deg)", "table2-diagonal", "speed_mps", "m/s", None, None, None, None,
     None),
    ("Turn in place", "table2-turn", "turn_dps", "deg/s", 125, 100, 110, None, 110),
]
TEAMS = ["paper", "UT Austin Villa", "RoboCanes", "Bold Hearts", "magmaOffenburg"]
# The bar a Table 1 command must reach: zero falls and at least these.
BAR = {"table2-forward": 0.5, "table2-backward": 0.5, "table2-side": 0.3, "table2-turn": 60.0}


def cell(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


# Which per-motion set and key hold a Table 2 walk's top speed.
TOP_SPEED = {"table2-forward": ("forward", "max_vx_mps", "vx_mps", 1.0),
             "table2-backward": ("backward", "max_vx_back_mps", "vx_mps", -1.0),
             "table2-side": ("side", "max_vy_mps", "vy_mps", 1.0),
             "table2-turn": ("turn", "max_omega_radps", "omega_dps", 1.0)}


def top_speed_scenario(name, robot_type, out_dir):
    """The Table 2 scenario commanding robot_type's own top speed (the walk-vector
    clamp of its per-motion set, type 0's when it has none); the bundled files
    command type 0's. Returns the bundled name when nothing changes."""
    if name not in TOP_SPEED or robot_type in (None, 0):
        return name
    import yaml
    motion, key, axis, sign = TOP_SPEED[name]
    for t in (robot_type, 0):
        path = repo_path("walk", "config", f"type{t}", f"{motion}.yaml")
        if os.path.exists(path):
            break
    else:
        return name
    with open(path) as f:
        top = float(yaml.safe_load(f)["planner"][key])
    with open(repo_path("scenarios", "files", f"{name}.yaml")) as f:
        scn = yaml.safe_load(f)
    value = math.floor((math.degrees(top) if axis == "omega_dps" else top) * 1000) / 1000
    scn["timeline"][1][axis] = sign * value
    scn["description"] += f" (robot type {robot_type}: its top speed {value:g})"
    os.makedirs(out_dir, exist_ok=True)
    out = os.path.join(out_dir, f"{name}.yaml")
    with open(out, "w") as f:
        yaml.safe_dump(scn, f, sort_keys=False)
    return out


def run_one(args, name, seed, results):
    name = top_speed_scenario(name, args.robot_type, os.path.join(args.results, "bench",
                                                                   "scenarios"))
    if args.in_process:
        return run_episode(name, args.build, results, seed=seed, walk_params=args.walk_params,
                           plots=seed == args.seeds[0], quiet=True, robot_type=args.robot_type)
    return run_scenario(name, args.build, results, seed=seed, walk_params=args.walk_params,
                        server=args.server, monitor_port=args.monitor_port, quiet=True,
                        plots=seed == args.seeds[0], robot_type=args.robot_type)


def parse_args(argv=None):
    ap = argparse.ArgumentParser(prog="./run bench", description=__doc__)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--results", default="results")
    ap.add_argument("--seeds", default=None, help="simserver-lite seeds, e.g. 201-205 or 1,4 "
                    f"(default {seeds_text(seed_sets.BENCH)}, the bench's own, see rc3d/seeds.py; "
                    "each motion runs once per seed, the table shows the median)")
    ap.add_argument("--held-out", type=int, default=None, metavar="N",
                    help="also count falls in N in-process runs per motion on held-out seeds "
                    "(default 100; 0 = skip; default 0 with --server)")
    ap.add_argument("--jobs", type=int, default=None,
                    help="held-out runs at a time (default: one per core)")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=None,
                    help="robot type 0-4 (default: the scenarios' type 0, Table 2's robot); "
                    "types 1-4 walk each direction at their own sets' top speed")
    ap.add_argument("--in-process", action="store_true",
                    help="rc3d-episode instead of agent + simserver-lite over TCP (same "
                    "trajectories for the same kick-off cycle, faster)")
    ap.add_argument("--server", help="HOST:PORT of a running server instead of simserver-lite")
    ap.add_argument("--monitor-port", type=int, default=None)
    ap.add_argument("--only", nargs="*", help="scenario names (default: the whole set)")
    ap.add_argument("--walk-params", help="walk parameters for the agent: a walk/params YAML "
                    "file, 'tuned' (default: the tuned sets built into rc3d-agent) or 'paper' "
                    "(Table 1)")
    ap.add_argument("--runs", type=int, default=None,
                    help="with --server: run each motion N times against that one server "
                    "(default 1; its seed is the server's own, so --seeds does not apply)")
    args = ap.parse_args(argv)
    if args.server and args.in_process:
        ap.error("--in-process runs its own simserver-lite: drop --server")
    if args.server and args.seeds is not None:
        ap.error("--seeds picks simserver-lite seeds; a running server has its own seed "
                 "(e.g. REF_SEED): use --runs N to repeat each motion")
    if args.runs is not None and (not args.server or args.runs < 1):
        ap.error("--runs N (N >= 1) repeats runs against --server; without it use --seeds")
    try:
        # Against a running server the "seeds" are run numbers 1..N.
        args.seeds = (list(range(1, (args.runs or 1) + 1)) if args.server
                      else parse_seeds(args.seeds or seeds_text(seed_sets.BENCH)))
    except argparse.ArgumentTypeError as e:
        ap.error(f"--seeds: {e}")
    if args.held_out is None:
        args.held_out = 0 if args.server else 100
    if not 0 <= args.held_out <= len(seed_sets.HELD_OUT):
        ap.error(f"--held-out: between 0 and {len(seed_sets.HELD_OUT)}")
    if args.jobs is not None and args.jobs < 1:
        ap.error("--jobs must be at least 1")
    args.repeat_word = "runs" if args.server else "seeds"
    return args


def run_motion(args, name):
    """Every seed (or run) of one Table 2 scenario -> (reports, failures)."""
    runs, failed = [], 0
    for seed in args.seeds:
        results = args.results if seed == args.seeds[0] else os.path.join(
            args.results, "bench", args.repeat_word, str(seed))
        try:
            r = run_one(args, name, seed, results)
        except RunnerError as e:
            print(f"bench: {name} {args.repeat_word[:-1]} {seed}: {e}", file=sys.stderr)
            failed += 1
            continue
        print(f"  {args.repeat_word[:-1]} {seed}:", end="")
        print_report(r)
        runs.append(r)
        if r["agent_exit_code"] != 0:
            failed += 1
    return runs, failed


def table_row(args, motion, name, metric, unit, others, runs):
    """One line of the table: the median over the runs beside the other teams'."""
    r = runs[0]
    per_seed = [x.get(metric) for x in runs]
    ours = statistics.median(per_seed) if None not in per_seed else None
    falls = sum(x.get("falls") or 0 for x in runs)
    motion_note = ""
    if any(x.get("turn_incomplete") for x in runs):
        motion_note = " (turns incomplete)"
    if any(x.get("speed_window_incomplete") for x in runs):
        motion_note = " (stopped early)"
    values = {"this project": ours, **dict(zip(TEAMS, others))}
    active = [e for e in r["timeline"] if e["t_s"] <= 2.0][-1]
    commanded = (abs(active["omega_dps"]) if unit == "deg/s"
                 else (active["vx_mps"] ** 2 + active["vy_mps"] ** 2) ** 0.5)
    think = r.get("think_time_ms") or {}
    return {"motion": motion + motion_note, "motion_name": motion, "scenario": name,
            "metric": metric, "seeds": args.seeds, "per_seed": per_seed,
            "unit": unit, "values": values, "falls": falls,
            "commanded": commanded,
            "think_p50_ms": think.get("p50"), "think_p99_ms": think.get("p99"),
            "think_max_ms": think.get("max"), "bar": BAR.get(name),
            "meets_bar": (ours is not None and BAR.get(name) is not None and
                          ours >= BAR[name] and falls == 0)}


def table_text(args, rows, reports, held_out):
    header = (f"{'motion':<34} {'unit':<6} {'command':>7} {'this project':>12} {'paper':>6} {'UT':>5} "
              f"{'RoboCanes':>9} {'BoldH':>6} {'magma':>6} {'falls':>5} "
              f"{'think p50/p99/max ms':>22}")
    lines = [header, "-" * len(header)]
    for row in rows:
        v = row["values"]
        d = 1 if row["unit"] == "deg/s" else 2
        think = "/".join(cell(row[k], 3) for k in ("think_p50_ms", "think_p99_ms", "think_max_ms"))
        lines.append(f"{row['motion']:<34} {row['unit']:<6} {cell(row['commanded'], d):>7} "
                     f"{cell(v['this project'], d):>12} "
                     f"{cell(v['paper'], d):>6} {cell(v['UT Austin Villa'], d):>5} "
                     f"{cell(v['RoboCanes'], d):>9} {cell(v['Bold Hearts'], d):>6} "
                     f"{cell(v['magmaOffenburg'], d):>6} {str(row['falls']):>5} {think:>22}")
    motion_gen = next((r.get("motion") for r in reports.values()), None)
    lines.append("")
    lines.append(f"motion generator: {motion_gen}; positions from "
                 f"{next((r.get('position_source') for r in reports.values()), '-')}")
    lines.append("speeds: distance between the recorded positions at 2 s and 22 s after "
                 "PlayOn / 20 s; turn: time for 10 full turns (the paper, §3)")
    word = args.repeat_word
    lines.append(f"median over {word} {args.seeds[0]}-{args.seeds[-1]}" if len(args.seeds) > 1
                 and args.seeds == list(range(args.seeds[0], args.seeds[-1] + 1))
                 else f"median over {word} {args.seeds}")
    lines.append(f"server: {args.server or 'simserver-lite (fresh, sync mode, per run)'}")
    lines.append(f"falls: summed over the {word}; robot type "
                 f"{args.robot_type if args.robot_type is not None else 0}; "
                 f"{'in process (rc3d-episode)' if args.in_process else 'agent over TCP'}")
    lines += held_out_text(held_out, args.held_out, args.robot_type)
    return "\n".join(lines)


def main(argv=None):
    args = parse_args(argv)
    rows, reports, failed = [], {}, 0
    for motion, name, metric, unit, *others in TABLE2:
        if args.only and name not in args.only:
            continue
        runs, motion_failed = run_motion(args, name)
        failed += motion_failed
        if not runs:
            continue
        reports[name] = runs[0]
        rows.append(table_row(args, motion, name, metric, unit, others, runs))
    out_dir = os.path.join(args.results, "bench")
    os.makedirs(out_dir, exist_ok=True)
    held_out = {}
    if args.held_out:
        scenarios = {row["scenario"]: top_speed_scenario(
            row["scenario"], args.robot_type, os.path.join(out_dir, "scenarios"))
            for row in rows}
        print(f"\nheld-out seeds: {args.held_out} runs per motion, in process")
        held_out = run_held_out(args.build, scenarios, args.held_out, args.walk_params,
                                args.robot_type, args.jobs)
        failed += sum(len(v["errors"]) for v in held_out.values())
    table = table_text(args, rows, reports, held_out)
    print()
    print(table)
    bench = {"table": rows, "scenarios": reports, "table_text": table,
             "held_out": {"runs_per_motion": args.held_out,
                          "seeds": seeds_text(seed_sets.HELD_OUT[:args.held_out]),
                          "motions": held_out},
             "bar": {"falls": 0, "min": BAR, "think_p99_ms": 2.0}}
    try:
        from rc3d.runner import plots  # matplotlib only here
        bench["plot"] = os.path.basename(plots.bench_plot(out_dir, rows))
    except Exception as e:  # noqa: BLE001
        print(f"bench: plot failed: {e}", file=sys.stderr)
    with open(os.path.join(out_dir, "report.json"), "w") as f:
        json.dump(bench, f, indent=2)
    with open(os.path.join(out_dir, "table.txt"), "w") as f:
        f.write(table + "\n")
    print(f"\n-> {os.path.join(out_dir, 'report.json')}, table.txt, table2.png; "
          f"per-scenario plots in {args.results}/<scenario>/")
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
