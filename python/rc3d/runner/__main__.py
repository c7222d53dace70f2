"""./run scenario NAME [--server HOST:PORT]: one scenario, results in results/<name>/.

(python3 -m rc3d.runner with PYTHONPATH=python.)"""

import argparse
import os
import sys

from rc3d.runner.episode import run_episode
from rc3d.runner.errors import RunnerError
from rc3d.runner.report import print_report
from rc3d.runner.sockets import run_scenario


def main():
    ap = argparse.ArgumentParser(prog="./run scenario", description=__doc__)
    ap.add_argument("names", nargs="+", metavar="NAME", help="bundled scenario name or file")
    ap.add_argument("--server", help="HOST:PORT agent port of a running server "
                    "(default: start simserver-lite in sync mode on free ports)")
    ap.add_argument("--monitor-port", type=int, default=None,
                    help="monitor port of --server (default 3200)")
    ap.add_argument("--build", default="build/release", help="build folder")
    ap.add_argument("--results", default="results", help="results folder")
    ap.add_argument("--seed", type=int, default=1, help="simserver-lite seed")
    ap.add_argument("--no-plots", action="store_true")
    ap.add_argument("--walk-params", help="walk parameters for the agent: a walk/params YAML file, 'tuned' (default, walk/config/simserver-lite.yaml) or 'paper' (Table 1)")
    ap.add_argument("--vision-ground-truth", action="store_true",
                    help="start simserver-lite with --ground-truth-in-see: the agent then "
                    "localises with mypos/myorien instead of its walk odometry")
    ap.add_argument("--in-process", action="store_true",
                    help="run simserver-lite's cycle and the agent in one process "
                    "(rc3d-episode, no sockets, same trajectory for the same seed)")
    ap.add_argument("--push-method", choices=("rc3dPush", "ball"),
                    help="how the scenario's pushes reach the robot over sockets: rc3dPush "
                    "(simserver-lite's impulse on the torso) or ball (a ball thrown with the "
                    "trainer command, any server); default rc3dPush if the server sends "
                    "rc3dGT, else ball")
    ap.add_argument("--quiet", action="store_true")
    args = ap.parse_args()
    failed = 0
    for name in args.names:
        try:
            if args.in_process and args.server:
                raise RunnerError("--in-process runs its own simserver-lite: drop --server")
            if args.in_process:
                r = run_episode(name, args.build, args.results, seed=args.seed,
                                walk_params=args.walk_params, plots=not args.no_plots,
                                quiet=args.quiet)
            else:
                r = run_scenario(name, args.build, args.results, server=args.server,
                                 monitor_port=args.monitor_port, quiet=args.quiet,
                                 seed=args.seed, plots=not args.no_plots,
                                 vision_ground_truth=args.vision_ground_truth,
                                 walk_params=args.walk_params, push_method=args.push_method)
        except RunnerError as e:
            print(f"run scenario: {e}", file=sys.stderr)
            failed += 1
            continue
        print_report(r)
        print(f"    -> {os.path.join(args.results, r['scenario'], 'report.json')}")
        if r["agent_exit_code"] != 0 or not r["completed"]:
            failed += 1
    return 1 if failed else 0


if __name__ == "__main__":
    sys.exit(main())
