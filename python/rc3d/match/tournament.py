"""./run tournament --games N [--left rc3d|CMD] --opponent CMD [--server lite|stock]
                  [--workers K | --scheduler tcp://HOST:PORT] [match options]

N matches of one team (--left, "ours") against an opponent, on Dask workers (a
LocalCluster of K single-threaded workers by default), each match with its own
server (simserver-lite, or the stock one with --server stock) on free ports and seed
--seed + i. Writes
results/tournament/<id>/: a folder per game (what ./run match writes), games.csv and
games.json (a row per game), summary.json (wins, draws, losses, goals for and
against, the mean goal difference per game and per half with its standard error)
and prints a short table. A game that did not end normally (the server went away, an
error) is listed but left out of the statistics.
"""

import argparse
import csv
import json
import math
import os
import statistics
import sys
import time

from rc3d.match.__main__ import add_match_options, check_match_options, match_config
from rc3d.match.match import run_match
from rc3d.match.teams import stop_on_signals
from rc3d.optimize.workers import connect

COMPLETE = ("game over", "half over")
CSV_FIELDS = ["game", "seed", "our_side", "goals_for", "goals_against", "goal_difference",
              "result", "half1_for", "half1_against", "half2_for", "half2_against", "ended",
              "wall_s", "folder"]


def parse_args(argv):
    p = argparse.ArgumentParser(prog="./run tournament", description=__doc__,
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("--games", type=int, required=True)
    add_match_options(p)
    p.add_argument("--opponent", required=True, metavar="CMD",
                   help="the opponent's command template (or rc3d)")
    p.add_argument("--alternate-sides", action="store_true",
                   help="our team plays right in every second game")
    p.add_argument("--seed", type=int, default=1, help="seed of game 0 (then +1 a game)")
    p.add_argument("--workers", type=int, default=2, help="LocalCluster workers (default 2)")
    p.add_argument("--scheduler", metavar="tcp://HOST:PORT",
                   help="a running Dask scheduler instead of a LocalCluster")
    p.add_argument("--scheduler-timeout", type=float, default=30.0, help=argparse.SUPPRESS)
    p.add_argument("--results", default=os.path.join("results", "tournament"), metavar="DIR")
    p.add_argument("--id", help="the tournament's folder name (default: date and time)")
    args = p.parse_args(argv)
    check_match_options(p, args)
    if args.games < 1:
        p.error("--games must be >= 1")
    if args.server not in ("lite", "stock"):
        p.error("a tournament starts its own servers: --server lite or stock")
    args.build = os.path.abspath(args.build)
    return args


def game_configs(args, out_dir):
    """One match configuration per game, with the side our team plays."""
    configs = []
    for i in range(args.games):
        ours_right = args.alternate_sides and i % 2 == 1
        left, right = (args.opponent, args.left) if ours_right else (args.left, args.opponent)
        cfg = match_config(args, os.path.join(out_dir, f"game-{i:03d}"), f"game-{i:03d}",
                           args.seed + i, left, right, quiet=True)
        configs.append((i, "right" if ours_right else "left", cfg))
    return configs


def play_game(index, our_side, cfg):
    """One game on a worker: its row (what games.csv holds)."""
    s = run_match(cfg, log=lambda line: None)
    other = "right" if our_side == "left" else "left"
    gf, ga = s["score"][our_side], s["score"][other]
    halves = s["goals_by_half"]
    return {"game": index, "seed": cfg.seed, "our_side": our_side, "goals_for": gf,
            "goals_against": ga, "goal_difference": gf - ga,
            "result": "W" if gf > ga else "L" if gf < ga else "D",
            "half1_for": halves["1"][our_side], "half1_against": halves["1"][other],
            "half2_for": halves["2"][our_side], "half2_against": halves["2"][other],
            "ended": s["ended"], "wall_s": s["wall_s"], "folder": cfg.out_dir,
            "message": s["message"]}


def mean_se(values):
    """(mean, standard error) of the values; se None below two values."""
    if not values:
        return None, None
    mean = statistics.fmean(values)
    se = statistics.stdev(values) / math.sqrt(len(values)) if len(values) > 1 else None
    return mean, se


def summarise(rows, halves):
    """summary.json's statistics from the rows of the games that ended normally."""
    done = [r for r in rows if r["ended"] in COMPLETE]
    per_half = [r[f"half{h}_for"] - r[f"half{h}_against"] for r in done
                for h in range(1, halves + 1)]
    gd_mean, gd_se = mean_se([r["goal_difference"] for r in done])
    half_mean, half_se = mean_se(per_half)
    return {"games": len(rows), "games_complete": len(done),
            "wins": sum(r["result"] == "W" for r in done),
            "draws": sum(r["result"] == "D" for r in done),
            "losses": sum(r["result"] == "L" for r in done),
            "goals_for": sum(r["goals_for"] for r in done),
            "goals_against": sum(r["goals_against"] for r in done),
            "goal_difference_mean": gd_mean, "goal_difference_se": gd_se,
            "halves": len(per_half), "goal_difference_per_half_mean": half_mean,
            "goal_difference_per_half_se": half_se,
            "incomplete": [{"game": r["game"], "ended": r["ended"], "message": r["message"]}
                           for r in rows if r["ended"] not in COMPLETE]}


def fmt(v, spec=".2f"):
    return "-" if v is None else format(v, spec)


def table(rows, summary):
    lines = [" game  seed  side   for  against  diff  result  ended"]
    for r in rows:
        lines.append(f" {r['game']:4d}  {r['seed']:4d}  {r['our_side']:5s}  {r['goals_for']:4d}"
                     f"  {r['goals_against']:7d}  {r['goal_difference']:+4d}  {r['result']:6s}"
                     f"  {r['ended']}")
    s = summary
    lines.append(f"W/D/L {s['wins']}/{s['draws']}/{s['losses']} of {s['games_complete']} "
                 f"complete games; goals {s['goals_for']}:{s['goals_against']}; goal "
                 f"difference {fmt(s['goal_difference_mean'], '+.2f')} +- "
                 f"{fmt(s['goal_difference_se'])} a game, "
                 f"{fmt(s['goal_difference_per_half_mean'], '+.2f')} +- "
                 f"{fmt(s['goal_difference_per_half_se'])} a half ({s['halves']} halves)")
    return "\n".join(lines)


def write(out_dir, rows, summary, args):
    with open(os.path.join(out_dir, "games.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS, extrasaction="ignore")
        w.writeheader()
        w.writerows(rows)
    with open(os.path.join(out_dir, "games.json"), "w") as f:
        json.dump(rows, f, indent=2)
    summary = {**summary, "command": " ".join(sys.argv), "ours": args.left,
               "opponent": args.opponent, "halves_per_game": args.halves,
               "half_time_s": args.half_time, "sync": args.sync}
    with open(os.path.join(out_dir, "summary.json"), "w") as f:
        json.dump(summary, f, indent=2)


def main(argv=None):
    args = parse_args(argv)
    stop_on_signals()
    out_dir = os.path.abspath(os.path.join(args.results,
                                           args.id or time.strftime("%Y%m%d-%H%M%S")))
    os.makedirs(out_dir, exist_ok=True)
    configs = game_configs(args, out_dir)
    print(f"==> tournament: {args.games} game(s) of {args.left} against {args.opponent} "
          f"into {out_dir}", flush=True)
    client = connect(args)
    try:
        futures = [client.submit(play_game, i, side, cfg, pure=False)
                   for i, side, cfg in configs]
        rows = []
        for fut in futures:
            row = fut.result()
            rows.append(row)
            print(f"    game {row['game']}: {row['goals_for']}:{row['goals_against']} "
                  f"({row['our_side']}, {row['ended']}, {row['wall_s']:.0f} s wall)",
                  flush=True)
    finally:
        client.close()
        if getattr(client, "cluster", None) is not None:
            client.cluster.close()
    summary = summarise(rows, args.halves)
    write(out_dir, rows, summary, args)
    print(table(rows, summary))
    return 0 if summary["games_complete"] == len(rows) else 1


if __name__ == "__main__":
    sys.exit(main())
