"""./run match [--left rc3d|CMD] [--right rc3d|CMD] [--server lite|stock|HOST:PORT]
             [--halves 1|2] [--half-time S] [--results DIR] [--sync|--real-time] [--seed N]

Plays one match and writes results/match/<id>/ (score.json, events.json,
players.csv, ball_track.csv, summary.png; game.log and a video when the server
records and ./run render exists). CMD is a shell command template with {host},
{port}, {mport}, {team}, {players} and {log_dir}, e.g.
  'UT_TEAM={team} $RC3D_STOCK_TOOLS_DIR/run_ut_team.sh {port} {mport}'
(the UT Austin Villa base team; REF must name the refserver build); `rc3d` is our
own team (./run team). Exit status: 0 when the match was played to its end, 3 when
the server went away, 1 on any other failure.
"""

import argparse
import os
import sys
import time
from types import SimpleNamespace

from rc3d.match.match import RULE_HALF_TIME_S, run_match
from rc3d.match.teams import OURS, stop_on_signals

DEFAULT_MONITOR_PORT = 3200
EXIT_SERVER_GONE = 3


def add_match_options(p):
    """The options ./run match and ./run tournament share."""
    p.add_argument("--build", default="build/release", help=argparse.SUPPRESS)
    p.add_argument("--left", default=OURS, metavar="rc3d|CMD",
                   help="the left team (default rc3d: ./run team)")
    p.add_argument("--server", default="lite", metavar="lite|stock|HOST:PORT",
                   help="simserver-lite started here (default), a stock rcssserver3d started "
                        "here (REF and RC3D_STOCK_TOOLS_DIR: the refserver build and scripts) "
                        "or a running server")
    p.add_argument("--monitor-port", type=int, default=DEFAULT_MONITOR_PORT,
                   help="with --server HOST:PORT: its monitor port (default 3200)")
    p.add_argument("--halves", type=int, choices=(1, 2), default=2)
    p.add_argument("--half-time", type=float, default=RULE_HALF_TIME_S, metavar="S",
                   help="game seconds per half, at most 300 (the rule; default)")
    mode = p.add_mutually_exclusive_group()
    mode.add_argument("--sync", dest="sync", action="store_true", default=True,
                      help="simserver-lite in sync mode (default): as fast as the agents")
    mode.add_argument("--real-time", dest="sync", action="store_false",
                      help="simserver-lite in real time (20 ms a cycle)")
    p.add_argument("--sync-timeout", type=float, default=60.0, metavar="S",
                   help="sync mode: simserver-lite drops an agent silent this long (default "
                        "60: 22 agents on a busy machine can wait seconds for the CPU)")
    p.add_argument("--physics-threads", type=int, default=1, metavar="N",
                   help="simserver-lite: ODE island threads (default 1; results do not change)")
    p.add_argument("--players", type=int, default=11, help="players per team (default 11)")
    p.add_argument("--connect-timeout", type=float, default=120.0, metavar="S",
                   help="wall seconds for every player to appear (default 120)")
    p.add_argument("--wall-limit", type=float, metavar="S",
                   help="end a match after this much wall time (default 20 x its game time "
                        "+ 300 s)")


def check_match_options(p, args):
    if not 0 < args.half_time <= RULE_HALF_TIME_S:
        p.error(f"--half-time {args.half_time:g}: must be in (0, {RULE_HALF_TIME_S:g}]")
    if not 1 <= args.physics_threads <= 64:
        p.error(f"--physics-threads {args.physics_threads}: must be 1-64")
    if not 1 <= args.players <= 11:
        p.error("--players must be 1-11")
    if args.wall_limit is None:
        args.wall_limit = 20 * args.halves * args.half_time + 300


def team_names(left, right):
    """The names the harness gives the sides: `rc3d` for ours (rc3d_l / rc3d_r when
    both are), `left` / `right` for a command."""
    if left == OURS and right == OURS:
        return {"left": "rc3d_l", "right": "rc3d_r"}
    return {"left": "rc3d" if left == OURS else "left",
            "right": "rc3d" if right == OURS else "right"}


def match_config(args, out_dir, match_id, seed, left, right, quiet=False, video=False):
    """What run_match needs, from parsed options."""
    return SimpleNamespace(
        build=args.build, left=left, right=right, server=args.server,
        monitor_port=args.monitor_port, halves=args.halves, half_time_s=args.half_time,
        sync=args.sync, seed=seed, players=args.players, team_names=team_names(left, right),
        connect_timeout_s=args.connect_timeout, wall_limit_s=args.wall_limit,
        sync_timeout_s=args.sync_timeout, physics_threads=args.physics_threads,
        out_dir=out_dir, match_id=match_id, video=video,
        progress_s=1e9 if quiet else 5.0)


def parse_args(argv):
    p = argparse.ArgumentParser(prog="./run match", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    add_match_options(p)
    p.add_argument("--right", default=OURS, metavar="rc3d|CMD",
                   help="the right team (default rc3d)")
    p.add_argument("--seed", type=int, default=1, help="simserver-lite's seed (default 1)")
    p.add_argument("--results", default=os.path.join("results", "match"), metavar="DIR",
                   help="where the match's folder goes (default results/match)")
    p.add_argument("--id", help="the match's folder name (default: date, time and seed)")
    p.add_argument("--no-video", dest="video", action="store_false",
                   help="no video even when the server records and ./run render exists")
    args = p.parse_args(argv)
    check_match_options(p, args)
    return args


def main(argv=None):
    args = parse_args(argv)
    stop_on_signals()
    match_id = args.id or time.strftime("%Y%m%d-%H%M%S") + f"-seed{args.seed}"
    out_dir = os.path.join(args.results, match_id)
    cfg = match_config(args, out_dir, match_id, args.seed, args.left, args.right,
                       video=args.video)
    summary = run_match(cfg, log=lambda s: print(s, flush=True))
    print(f"==> {summary['teams']['left'] or 'left'} {summary['score']['left']} : "
          f"{summary['score']['right']} {summary['teams']['right'] or 'right'}  "
          f"({summary['ended']}, {summary['wall_s']:.0f} s wall)")
    for g in summary["goals"]:
        who = g["scorer"]
        scorer = f"{who['side']} {who['unum']} ({who['method']})" if who else \
            "unknown (no positions from this server)"
        print(f"    goal {g['side']:5s} half {g['half']} t {g['time_s']:.1f} s  scorer {scorer}")
    if summary["message"]:
        print(f"    {summary['message']}", file=sys.stderr)
    if summary.get("video"):
        print(f"    video: {summary['video']}")
    print(f"    results in {out_dir}/ (score.json, events.json, players.csv, summary.png)")
    if summary["ended"] == "server went away":
        return EXIT_SERVER_GONE
    return 0 if summary["ended"] in ("game over", "half over") else 1


if __name__ == "__main__":
    sys.exit(main())
