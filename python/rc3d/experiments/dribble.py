"""./run experiment dribble: the unopposed dribble to their goal, on simserver-lite
in process (rc3d-dribble, tests/soccer/dribble_episode.hpp).

One player of the left team (number 11, the robot type asked for) stands, is
moved by the trainer to a start spot, the ball is put, play on; the episode ends
at a goal, the ball out of play, or the timeout. Spots (rc3d-dribble
--list-spots): the ball at the centre with the player behind it (centre) or
beside it facing the touch line (centre_side), and 5 m out from the goal at
40 deg either side with the player 0.8 m behind it facing along the field
(near_left, near_right). The seed picks the server's vision and beam noise.

Per spot, over the seeds:

- goals: episodes that ended in a goal; the others end in a timeout or a play
  mode (the ball out over a line);
- time: to the goal (of the goals), s;
- ball speed: the ball's progress toward the centre of their goal line over the
  episode's time, m/s (a goal counts the whole way);
- losses: the dribble lost the ball and lined up again;
- falls: the ground-truth torso below 0.25 m;
- dribbling: the fraction of the upright time spent pushing the ball (not lining
  up); commanded vx and |vy| while pushing it, m/s.

Writes results/dribble/ (or --results DIR): dribble.json (every episode) and
table.md. Standard library only.
"""
import json
import os
import statistics
import subprocess
import sys

from rc3d.experiments import experiment_parser, run_reporting, write_report
from rc3d.seeds import parse_seeds

EPISODE_TIMEOUT_S = 900  # wall time of one episode before it counts as hung


class DribbleError(Exception):
    """rc3d-dribble could not run (missing binary, bad arguments)."""


def exe(build):
    return os.path.join(build, "tests", "soccer", "rc3d-dribble")


def spots(build):
    try:
        proc = subprocess.run([exe(build), "--list-spots"], capture_output=True, text=True)
    except OSError as e:
        raise DribbleError(f"{exe(build)}: {e}") from e
    if proc.returncode != 0:
        raise DribbleError(f"{exe(build)} --list-spots: {proc.stderr.strip()[-300:]}")
    return proc.stdout.split()


def run_episode(build, spot, seed, robot_type, timeout_s):
    cmd = [exe(build), "--spot", spot, "--seed", str(seed), "--type", str(robot_type),
           "--timeout", f"{timeout_s:g}"]
    try:
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=EPISODE_TIMEOUT_S)
    except (OSError, subprocess.TimeoutExpired) as e:
        raise DribbleError(f"{' '.join(cmd)}: {e}") from e
    if proc.returncode != 0:
        raise DribbleError(f"{' '.join(cmd)}: {proc.stderr.strip()[-300:]}")
    return json.loads(proc.stdout)


def mean(values):
    v = list(values)
    return statistics.fmean(v) if v else None


def summarise(episodes):
    goals = [e for e in episodes if e["goal"]]
    speeds = [e["ball_speed_mps"] for e in episodes]
    return {"episodes": len(episodes), "goals": len(goals),
            "time_to_goal_s": mean(e["time_s"] for e in goals),
            "time_to_goal_max_s": max((e["time_s"] for e in goals), default=None),
            "ball_speed_mps": mean(speeds),
            "ball_speed_sigma_mps": statistics.pstdev(speeds) if speeds else None,
            "losses": sum(e["losses"] for e in episodes),
            "falls": sum(e["falls"] for e in episodes),
            "dribbling_fraction": mean(e["dribbling_fraction"] for e in episodes),
            "mean_vx_mps": mean(e["mean_vx_mps"] for e in episodes),
            "mean_abs_vy_mps": mean(e["mean_abs_vy_mps"] for e in episodes),
            "ends": {end: sum(e["end"] == end for e in episodes)
                     for end in sorted({e["end"] for e in episodes})}}


def describe(e):
    return (f"  {e['spot']:11s} seed {e['seed']:4d}: {e['end']:16s} {e['time_s']:6.1f} s, "
            f"ball {e['ball_speed_mps']:+.3f} m/s, losses {e['losses']}, falls {e['falls']}, "
            f"dribbling {e['dribbling_fraction']:.2f}, vx {e['mean_vx_mps']:.2f} "
            f"|vy| {e['mean_abs_vy_mps']:.2f}")


def row(name, s):
    def f(x, fmt):
        return fmt.format(x) if x is not None else "-"
    ends = ", ".join(f"{k} {v}" for k, v in s["ends"].items() if k != "goal") or "-"
    return (f"| {name} | {s['goals']}/{s['episodes']} | {f(s['time_to_goal_s'], '{:.1f}')} "
            f"(max {f(s['time_to_goal_max_s'], '{:.1f}')}) | "
            f"{f(s['ball_speed_mps'], '{:.3f}')} ± {f(s['ball_speed_sigma_mps'], '{:.3f}')} | "
            f"{s['losses']} | {s['falls']} | {f(s['dribbling_fraction'], '{:.2f}')} | "
            f"{f(s['mean_vx_mps'], '{:.2f}')} / {f(s['mean_abs_vy_mps'], '{:.2f}')} | {ends} |")


def write(results, report):
    seeds = report["seeds"]
    lines = [f"Robot type {report['robot_type']}, seeds {seeds[0]}-{seeds[-1]} "
             f"({len(seeds)}), timeout {report['timeout_s']:g} s, simserver-lite in process "
             "(rc3d-dribble)", "",
             "| spot | goals | time to goal, s | ball speed to goal, m/s (mean ± σ) | losses | "
             "falls | dribbling | vx / abs(vy), m/s | other ends |",
             "|---|---|---|---|---|---|---|---|---|"]
    lines += [row(name, s) for name, s in report["summary"].items()]
    write_report(results, "dribble.json", report, lines)


def run(args):
    os.makedirs(args.results, exist_ok=True)
    names = args.spots or spots(args.build)
    report = {"robot_type": args.robot_type, "seeds": args.seeds, "timeout_s": args.timeout,
              "summary": {}, "episodes": {}}
    every = []
    for name in names:
        episodes = []
        for seed in args.seeds:
            e = run_episode(args.build, name, seed, args.robot_type, args.timeout)
            print(describe(e), flush=True)
            episodes.append(e)
        report["episodes"][name] = episodes
        report["summary"][name] = summarise(episodes)
        every += episodes
    report["summary"]["all"] = summarise(every)
    write(args.results, report)


def main(argv=None):
    ap = experiment_parser("dribble", __doc__)
    ap.add_argument("--seeds", type=parse_seeds, default=parse_seeds("1-10"),
                    help="one episode per seed and spot (default 1-10)")
    ap.add_argument("--spots", nargs="+", help="start spots (default: all of rc3d-dribble --list-spots)")
    ap.add_argument("--robot-type", type=int, choices=range(5), default=0)
    ap.add_argument("--timeout", type=float, default=90.0,
                    help="of play per episode, s (default 90)")
    return run_reporting("dribble", run, ap.parse_args(argv), DribbleError)


if __name__ == "__main__":
    sys.exit(main())
