"""./run experiment push-recovery: the largest push the walk survives, with and
without active balance.

For each push direction (front, back, left, right: where the push moves the
torso, in the robot frame; "front" is a push from behind), while standing and
while walking forward at 0.3 m/s, with the walk's active balance on (the tuned
per-motion sets) and off (the same sets with every balance gain zeroed), and per
seed: bisection on the impulse (N*s, on the torso centre, simserver-lite's
rc3dPush) for the largest push after which the robot does not fall (ground
truth torso z < 0.25 m before the episode ends). Every episode runs in process
(rc3d-episode, the socket path's cycle without sockets). Writes
results/push-recovery/ (or --results DIR): table.md, results.csv, results.json,
push_recovery.png, push_recovery_phase.png (walking: survived against the gait
phase). `--replot [DIR [MORE...]]` rebuilds the table and plots from
DIR/results.json, adding the runs of each MORE/results.json (e.g. a --balance
x2.5,x5 run beside the on/off one), without running an episode.

Is "the largest push survived" a threshold? Not quite: a fall depends on the push
and on where in its gait the robot is, so survival need not be monotone in the
impulse. The bisection assumes it is; --check N then runs N impulses spread
below the bisection's answer, and every row reports the lowest impulse that made
the robot fall among all it tried (lowest_fell_ns) beside the largest survived
below the bisection's boundary (survived_ns). Walking, seed N pushes at a later
phase of the gait cycle than seed N-1 (seeds 1-10 cover one cycle),
so the seeds sample the gait phase as well as the noise.
"""

import argparse
import concurrent.futures
import os
import shutil
import sys
import tempfile

from rc3d.experiments.push_episodes import (DIRECTIONS, MODES, ExperimentError, balance_scale,
                                            bisect_condition, write_walk_sets)
from rc3d.experiments.push_tables import replot, write_outputs
from rc3d.paths import repo_path
from rc3d.runner.errors import RunnerError
from rc3d.runner.processes import tool
from rc3d.seeds import parse_seeds


def choice_list(text, allowed, what):
    items = [x.strip() for x in text.split(",") if x.strip()]
    bad = [x for x in items if x not in allowed]
    if bad or not items:
        raise ExperimentError(f"--{what} {text}: expected a comma list of {', '.join(allowed)}")
    return items


def parse_args(argv):
    ap = argparse.ArgumentParser(prog="./run experiment push-recovery", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--build", default="build/release")
    ap.add_argument("--results", default=repo_path("results", "push-recovery"),
                    help="output folder (default results/push-recovery)")
    ap.add_argument("--seeds", default="1-10", help="simserver-lite seeds (default 1-10)")
    ap.add_argument("--directions", default="front,back,left,right")
    ap.add_argument("--modes", default="stand,walk", help="stand, walk (0.3 m/s forward)")
    ap.add_argument("--balance", default="on,off",
                    help="active balance settings, a comma list of on (the tuned gains), off "
                    "(all 0) and xK (the tuned gains times K, P gains capped at 2); "
                    "default on,off")
    ap.add_argument("--max-impulse", type=float, default=8.0, help="N*s, bisection top")
    ap.add_argument("--tolerance", type=float, default=0.05, help="N*s, bisection resolution (default 0.05)")
    ap.add_argument("--check", type=int, default=5,
                    help="impulses tried below each bisection's answer (default 5)")
    ap.add_argument("--jobs", type=int, default=2, help="episodes in parallel (default 2)")
    ap.add_argument("--replot", nargs="*", metavar="DIR",
                    help="no episodes: table and plots again from DIR/results.json "
                    "(default --results), adding the runs of every further DIR")
    args = ap.parse_args(argv)
    try:
        args.seeds_text = args.seeds
        args.seeds = parse_seeds(args.seeds)
    except argparse.ArgumentTypeError as e:
        ap.error(f"--seeds: {e}")
    try:
        args.directions = choice_list(args.directions, DIRECTIONS, "directions")
        args.modes = choice_list(args.modes, MODES, "modes")
        args.balance = [x.strip() for x in args.balance.split(",") if x.strip()]
        for b in args.balance:
            balance_scale(b)
        if not args.balance or len(set(args.balance)) != len(args.balance):
            raise ExperimentError("--balance: expected a comma list of on, off, xK, each once")
    except ExperimentError as e:
        ap.error(str(e))
    if not 0 < args.tolerance < args.max_impulse <= 100:
        ap.error("need 0 < --tolerance < --max-impulse <= 100 (N*s)")
    if args.check < 0:
        ap.error("--check must be 0 or more")
    if args.jobs < 1:
        ap.error("--jobs must be at least 1")
    return args


def main(argv=None):
    argv = sys.argv[1:] if argv is None else argv
    args = parse_args(argv)
    if args.replot is not None:
        dirs = args.replot or [args.results]
        try:
            md, files = replot(dirs[0], dirs[1:])
        except (OSError, KeyError, ExperimentError) as e:
            print(f"push-recovery --replot: {e}", file=sys.stderr)
            return 1
        print(md)
        print(f"-> {dirs[0]}/{files}")
        return 0
    args.command = "./run experiment push-recovery " + " ".join(argv)
    out_dir = args.results
    os.makedirs(out_dir, exist_ok=True)
    work = tempfile.mkdtemp(prefix="rc3d-push-recovery-")
    try:
        tool(args.build, "optimize", "rc3d-episode")  # a clear error if not built
        sets = {b: write_walk_sets(os.path.join(work, f"walk-{b}"), balance_scale(b))
                for b in args.balance}
        jobs = [(args.build, work, sets[b], m, d, s, args.max_impulse, args.tolerance,
                 args.check)
                for d in args.directions for m in args.modes for b in args.balance
                for s in args.seeds]
        print(f"push-recovery: {len(jobs)} bisections on {args.jobs} processes", flush=True)
        rows = []
        with concurrent.futures.ProcessPoolExecutor(args.jobs) as pool:
            for r in pool.map(bisect_condition, jobs):
                print(f"  {r['direction']:>5} {r['mode']:>5} balance {r['balance']:>3} seed "
                      f"{r['seed']}: survived {r['survived_ns']} N*s, fell at {r['fell_ns']} "
                      f"(lowest fall {r['lowest_fell_ns']}) "
                      f"({len(r['tried'])} episodes)", flush=True)
                rows.append(r)
    except (RunnerError, ExperimentError) as e:
        print(f"push-recovery: {e}", file=sys.stderr)
        return 1
    finally:
        shutil.rmtree(work, ignore_errors=True)
    md, files = write_outputs(out_dir, rows, args)
    print()
    print(md)
    print(f"-> {out_dir}/{files}")
    return 0


if __name__ == "__main__":
    sys.exit(main())
