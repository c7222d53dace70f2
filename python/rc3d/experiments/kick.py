"""./run experiment kick: the long kick and the pass, measured on simserver-lite
in process, or on a running server (--server HOST:PORT --monitor-port M: the
stock rcssserver3d, or simserver-lite over TCP).

In process (rc3d-episode, rc3d.kick_episode): the robot stands, the ball lies
where the kick wants it, the kick is asked for at 1 s and the ball rolls out.
On a server the same, with the ball put by the trainer's (ball ..) at the
kick-off and followed in the scene graph.
Per seed (beam and vision noise, and the ball up to --ball-jitter-m off where
the kick wants it, forward and sideways) one long kick with each foot, then
passes of the asked distances. Prints one line per kick and the table of:

- distance: ball travel, m (mean, sigma, min);
- direction: of the travel against the robot's heading, deg (mean, sigma);
- falls: the ground-truth torso below 0.25 m at any time;
- time to contact: from the request to the ball's first 2 cm, s (the walk's
  stop, the kick's shift and swing);
- pass error: travel minus the distance asked, m (mean, sigma, max |error|).

Writes results/kick/ (or --results DIR): kick.json (every kick) and table.md.
"""
import argparse
import json
import os
import random
import statistics
import sys
import tempfile

from rc3d.experiments import run_reporting
from rc3d.kick_episode import KickEpisodeError, run_kick, run_kick_on_server
from rc3d.paths import repo_path
from rc3d.seeds import parse_seeds


def spread(values):
    v = [x for x in values if x is not None]
    if not v:
        return None
    return {"mean": statistics.fmean(v), "sigma": statistics.pstdev(v), "min": min(v),
            "max": max(v), "n": len(v)}


def summarise(kicks):
    s = {"kicks": len(kicks), "falls": sum(k["fell"] for k in kicks),
         "distance_m": spread(k["distance_m"] for k in kicks),
         "direction_deg": spread(k["direction_deg"] for k in kicks),
         "contact_s": spread(k["contact_s"] for k in kicks),
         "no_contact": sum(k["contact_s"] is None for k in kicks)}
    errors = [k["distance_m"] - k["asked_m"] for k in kicks
              if k["asked_m"] is not None and k["distance_m"] is not None]
    if errors:
        s["pass_error_m"] = spread(errors)
        s["pass_error_m"]["max_abs"] = max(abs(e) for e in errors)
        s["within_1m"] = sum(abs(e) <= 1.0 for e in errors)
    return s


def describe(k):
    d = f"{k['distance_m']:5.2f} m" if k["distance_m"] is not None else "   -  "
    a = f"{k['direction_deg']:+6.1f} deg" if k["direction_deg"] is not None else "    -    "
    c = f"{k['contact_s']:.2f} s" if k["contact_s"] is not None else "-"
    asked = f" (asked {k['asked_m']:g} m)" if k["asked_m"] is not None else ""
    return (f"  seed {k['seed']:3d} {k['foot']:5s}: {d}{asked}, {a}, contact after {c}"
            + (", FELL" if k["fell"] else ""))


def row(name, s):
    def f(key, fmt):
        x = s.get(key)
        return f"{fmt.format(x['mean'])} ± {fmt.replace('+', '').format(x['sigma'])}" if x else "-"
    extra = ""
    if "pass_error_m" in s:
        e = s["pass_error_m"]
        extra = (f"{e['mean']:+.2f} ± {e['sigma']:.2f} (max {e['max_abs']:.2f}); "
                 f"{s['within_1m']}/{s['kicks']} within 1 m")
    dmin = f"{s['distance_m']['min']:.2f}" if s["distance_m"] else "-"
    return (f"| {name} | {s['kicks']} | {f('distance_m', '{:.2f}')} | {dmin} | "
            f"{f('direction_deg', '{:+.1f}')} | {s['falls']} | {f('contact_s', '{:.2f}')} | "
            f"{extra or '-'} |")


def write(results, report):
    with open(os.path.join(results, "kick.json"), "w") as f:
        json.dump(report, f, indent=1)
    seeds = report["seeds"]
    lines = [f"Robot type {report['robot_type'] or 0}, seeds {seeds[0]}-{seeds[-1]}, ball within "
             f"±{report['ball_jitter_m']} m of where the kick wants it, {report['where']}", "",
             "| kick | kicks | distance, m (mean ± σ) | min, m | direction, deg (mean ± σ) | "
             "falls | time to contact, s | pass error, m |", "|---|---|---|---|---|---|---|---|"]
    for name, s in report["summary"].items():
        lines.append(row(name, s))
    text = "\n".join(lines) + "\n"
    with open(os.path.join(results, "table.md"), "w") as f:
        f.write(text)
    print(text)


def ball_jitter(seed, jitter_m):
    """The ball's offset from where the kick wants it for this seed: uniform in
    +-jitter_m forward and sideways (an approach that does not stop exactly)."""
    rng = random.Random(seed)
    return rng.uniform(-jitter_m, jitter_m), rng.uniform(-jitter_m, jitter_m)


def run(args):
    os.makedirs(args.results, exist_ok=True)
    where = (f"the server at {args.server} (monitor port {args.monitor_port}), over TCP"
             if args.server else "simserver-lite in process (rc3d-episode)")
    report = {"robot_type": args.robot_type, "seeds": args.seeds, "kick_params": args.kick_params,
              "ball_jitter_m": args.ball_jitter_m, "where": where, "summary": {}, "kicks": {}}
    plan = [(f"long {foot}", foot, None) for foot in args.feet]
    plan += [(f"pass {d:g} m", "right", d) for d in args.pass_distances]
    with tempfile.TemporaryDirectory(prefix="rc3d-kick-") as scratch:
        for name, foot, distance in plan:
            kicks = []
            for seed in args.seeds if distance is None else args.seeds[:args.pass_seeds]:
                offset = ball_jitter(seed, args.ball_jitter_m)
                if args.server:
                    k = run_kick_on_server(args.build, args.server, args.monitor_port, seed, foot,
                                           distance, robot_type=args.robot_type,
                                           kick_params=args.kick_params, ball_offset_m=offset,
                                           scratch=scratch)
                else:
                    k = run_kick(args.build, seed, foot, distance, robot_type=args.robot_type,
                                 kick_params=args.kick_params, scratch=scratch,
                                 ball_offset_m=offset)
                kicks.append(k)
                print(describe(k), flush=True)
            report["kicks"][name] = kicks
            report["summary"][name] = summarise(kicks)
    write(args.results, report)


def main(argv=None):
    ap = argparse.ArgumentParser(prog="./run experiment kick", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release", help="build folder (default build/release)")
    ap.add_argument("--results", default=repo_path("results", "kick"))
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("1-50"),
                    help="long kicks: one per seed and foot (default 1-50)")
    ap.add_argument("--feet", nargs="+", choices=("right", "left"), default=["right", "left"])
    ap.add_argument("--pass-distances", type=float, nargs="*", default=[3, 5, 7, 9],
                    help="passes asked for, m (default 3 5 7 9; none: long kicks only)")
    ap.add_argument("--pass-seeds", type=int, default=10, help="passes per distance (default 10)")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=None)
    ap.add_argument("--ball-jitter-m", type=float, default=0.02,
                    help="the ball lies up to this far off where the kick wants it, forward and "
                    "sideways, drawn per seed (default 0.02)")
    ap.add_argument("--kick-params", help="every kick with this shape (rc3d-agent --kick-params)")
    ap.add_argument("--server", help="HOST:PORT of a running server (default: in process)")
    ap.add_argument("--monitor-port", type=int, help="its monitor port (default 3200)")
    args = ap.parse_args(argv)
    if args.kick_params:
        args.kick_params = os.path.abspath(args.kick_params)
    return run_reporting("kick", run, args, KickEpisodeError)


if __name__ == "__main__":
    sys.exit(main())
