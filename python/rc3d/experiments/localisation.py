"""./run experiment localisation: how far the agent's own pose is from the truth.

Runs scenario 1 and the Table 2 set with the agent localising from vision (no
mypos), and reads each run's `localisation` block (rc3d.runner.localisation,
localisation_metrics): per run the RMS and max of the position and heading errors
while walking, and the walk odometry's RMS alone; for scenario 1 also how far from
its start the robot ended (it walks back by its own estimate).

Against simserver-lite (default) every run is in process with its own seed.
With --server HOST:PORT every run goes to that one long-lived server, one after
another (the runner resets the game before each), --runs times per scenario.

Writes results/localisation/ (or --results DIR): localisation.json (every run)
and table.md (medians of the per-run RMS, the largest error of any run).
"""

import argparse
import json
import os
import statistics
import subprocess
import sys

from rc3d.paths import module_command, python_env, repo_path
from rc3d.seeds import parse_seeds

SCENARIOS = ["paper-scenario-1", "table2-forward", "table2-backward", "table2-side",
             "table2-diagonal", "table2-turn"]


def run_record(report):
    """The figures of one run from its report.json, or an error text."""
    loc = report.get("localisation") or {}
    walking = loc.get("estimate_walking")
    if not report.get("completed") or walking is None:
        return {"error": report.get("agent_error") or report.get("error")
                or "no localisation figures (run incomplete or no truth)"}
    return {
        "rms_m": walking["rms_m"], "max_m": walking["max_m"],
        "rms_deg": walking["rms_deg"], "max_deg": walking["max_deg"],
        "odometry_rms_m": (loc.get("odometry") or {}).get("rms_m"),
        "final_error_m": report.get("final_position_error_m"),
        "falls": report.get("falls") or 0,
        "truth": loc.get("truth"),
    }


def summarise(runs):
    """Per scenario: medians of the per-run RMS, max of the per-run max, runs ok/total."""
    ok = [r for r in runs if "error" not in r]
    if not ok:
        return {"runs": len(runs), "ok": 0}
    out = {"runs": len(runs), "ok": len(ok),
           "rms_m": statistics.median(r["rms_m"] for r in ok),
           "max_m": max(r["max_m"] for r in ok),
           "rms_deg": statistics.median(r["rms_deg"] for r in ok),
           "max_deg": max(r["max_deg"] for r in ok),
           "falls": sum(r["falls"] for r in ok)}
    odo = [r["odometry_rms_m"] for r in ok if r["odometry_rms_m"] is not None]
    if odo:
        out["odometry_rms_m"] = statistics.median(odo)
    finals = [r["final_error_m"] for r in ok if r["final_error_m"] is not None]
    if finals:
        out["final_error_m"] = [min(finals), max(finals)]
    return out


def table(summary, where):
    lines = [f"Localisation while walking, {where}: medians of the per-run RMS, the largest "
             "error of any run.", "",
             "| run | runs ok | position RMS / max, m | heading RMS / max, deg | "
             "odometry alone, RMS m | end from start, m | falls |",
             "|---|---|---|---|---|---|---|"]
    for name, s in summary.items():
        if not s.get("ok"):
            lines.append(f"| `{name}` | 0/{s['runs']} | - | - | - | - | - |")
            continue
        final = s.get("final_error_m")
        final_txt = (f"{final[0]:.3f}-{final[1]:.3f}" if final and name == "paper-scenario-1"
                     else "-")
        odo = s.get("odometry_rms_m")
        lines.append(f"| `{name}` | {s['ok']}/{s['runs']} | {s['rms_m']:.3f} / {s['max_m']:.3f} | "
                     f"{s['rms_deg']:.2f} / {s['max_deg']:.2f} | "
                     f"{'-' if odo is None else f'{odo:.2f}'} | {final_txt} | {s['falls']} |")
    return "\n".join(lines) + "\n"


def run_scenario(args, name, seed, out_dir):
    """One run through the project's runner; returns its report (or an error record)."""
    cmd = module_command("rc3d.runner", "--build", args.build, "--results", out_dir,
                         "--no-plots", "--quiet", name)
    if args.server:
        cmd += ["--server", args.server, "--monitor-port", str(args.monitor_port)]
    else:
        cmd += ["--in-process", "--seed", str(seed)]
    proc = subprocess.run(cmd, capture_output=True, text=True, env=python_env())
    report_path = os.path.join(out_dir, name, "report.json")
    if not os.path.exists(report_path):
        tail = (proc.stderr or proc.stdout).strip().splitlines()[-3:]
        return {"completed": False, "error": f"runner exit {proc.returncode}: {' | '.join(tail)}"}
    with open(report_path) as f:
        return json.load(f)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./run experiment localisation", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default=repo_path("build", "release"))
    ap.add_argument("--results", default=repo_path("results", "localisation"))
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("1-5"),
                    help="simserver-lite seeds, in process (default 1-5)")
    ap.add_argument("--server", help="HOST:PORT of a running server (e.g. a stock rcssserver3d)")
    ap.add_argument("--monitor-port", type=int, default=3200, help="its monitor port (default 3200)")
    ap.add_argument("--runs", type=int, default=3, help="with --server: runs per scenario (default 3)")
    ap.add_argument("--scenarios", default=",".join(SCENARIOS), help="comma list (default: all six)")
    args = ap.parse_args(argv)
    names = [n.strip() for n in args.scenarios.split(",") if n.strip()]
    if not names:
        ap.error("--scenarios: no names")
    if args.server and args.runs < 1:
        ap.error("--runs must be at least 1")
    repeats = list(range(1, args.runs + 1)) if args.server else args.seeds
    os.makedirs(args.results, exist_ok=True)
    records = {}
    for name in names:
        records[name] = []
        for k in repeats:
            out_dir = os.path.join(args.results, "runs", f"{name}-{k}")
            rec = run_record(run_scenario(args, name, k, out_dir))
            rec["run"] = k
            records[name].append(rec)
            status = rec.get("error") or (f"RMS {rec['rms_m']:.3f} m {rec['rms_deg']:.2f} deg, "
                                          f"max {rec['max_m']:.3f} m")
            print(f"  {name} {'run' if args.server else 'seed'} {k}: {status}", flush=True)
    summary = {name: summarise(runs) for name, runs in records.items()}
    where = (f"{args.server} (one server, {args.runs} runs per scenario in a row)" if args.server
             else f"simserver-lite in process, seeds {args.seeds[0]}-{args.seeds[-1]}")
    text = table(summary, where)
    with open(os.path.join(args.results, "table.md"), "w") as f:
        f.write(text)
    with open(os.path.join(args.results, "localisation.json"), "w") as f:
        json.dump({"where": where, "summary": summary, "runs": records}, f, indent=1)
    print(text)
    failed = sum(s["runs"] - s.get("ok", 0) for s in summary.values())
    if failed:
        print(f"{failed} run(s) gave no figures; see localisation.json", file=sys.stderr)
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
