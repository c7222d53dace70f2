#!/usr/bin/python3
"""./run bench: the Table 2 set on simserver-lite, a comparison table, results/bench/."""

import argparse
import json
import os
import sys

sys.path.insert(0, os.path.join(os.path.dirname(os.path.abspath(__file__)), "runner"))
import rc3d_runner  # noqa: E402

# walk-paper.txt Table 2 (RoboCup 2012 final round); None = not reported.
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
# Table 1 commands = this bar (zero falls and at least these).
BAR = {"table2-forward": 0.5, "table2-backward": 0.5, "table2-side": 0.3, "table2-turn": 60.0}


def cell(v, digits=2):
    return "-" if v is None else f"{v:.{digits}f}"


def main():
    ap = argparse.ArgumentParser(prog="./run bench", description=__doc__)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--results", default="results")
    ap.add_argument("--seed", type=int, default=1)
    ap.add_argument("--only", nargs="*", help="scenario names (default: the whole set)")
    ap.add_argument("--walk-params", help="walk parameters for the agent: a walk/params YAML file, 'tuned' (default, walk/config/simserver-lite.yaml) or 'paper' (Table 1)")
    args = ap.parse_args()
    rows, reports, failed = [], {}, 0
    for motion, name, metric, unit, *others in TABLE2:
        if args.only and name not in args.only:
            continue
        try:
            r = rc3d_runner.run_scenario(name, args.build, args.results, seed=args.seed,
                                         walk_params=args.walk_params)
        except rc3d_runner.RunnerError as e:
            print(f"bench: {name}: {e}", file=sys.stderr)
            failed += 1
            continue
        rc3d_runner.print_report(r)
        reports[name] = r
        ours = r.get(metric)
        motion_note = ""
        if r.get("turn_incomplete"):
            motion_note = f" ({r.get('turns_completed')} turns)"
        if r.get("speed_window_incomplete"):
            motion_note = f" (stopped at {r.get('duration_s')} s)"
        values = {"this project": ours, **dict(zip(TEAMS, others))}
        active = [e for e in r["timeline"] if e["t_s"] <= 2.0][-1]
        commanded = (abs(active["omega_dps"]) if unit == "deg/s"
                     else (active["vx_mps"] ** 2 + active["vy_mps"] ** 2) ** 0.5)
        think = r.get("think_time_ms") or {}
        rows.append({"motion": motion + motion_note, "motion_name": motion, "scenario": name,
                     "metric": metric,
                     "unit": unit, "values": values, "falls": r.get("falls"),
                     "commanded": commanded,
                     "think_p50_ms": think.get("p50"), "think_p99_ms": think.get("p99"),
                     "think_max_ms": think.get("max"), "bar": BAR.get(name),
                     "meets_bar": (ours is not None and BAR.get(name) is not None and
                                   ours >= BAR[name] and r.get("falls") == 0)})
        if r["agent_exit_code"] != 0:
            failed += 1
    out_dir = os.path.join(args.results, "bench")
    os.makedirs(out_dir, exist_ok=True)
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
                 "PlayOn / 20 s; turn: time for 10 full turns (walk-paper.txt §3)")
    table = "\n".join(lines)
    print()
    print(table)
    bench = {"table": rows, "scenarios": reports, "table_text": table,
             "bar": {"falls": 0, "min": BAR, "think_p99_ms": 2.0}}
    try:
        import rc3d_plots
        bench["plot"] = os.path.basename(rc3d_plots.bench_plot(out_dir, rows))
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
