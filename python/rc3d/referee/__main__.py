"""Referee scenarios on simserver-lite or the stock rcssserver3d 0.7.3.

    ./run referee NAME...|all [--server lite|stock] [--tools DIR] [--stock REF]
                  [--lite EXE] [--record DIR] [--compare DIR] [--monitor-log DIR]
                  [--seed N]

Each scenario (scenarios/referee/NAME.yaml, README there) runs on a fresh server in
sync mode and gives a referee trace (rc3d.referee.trace): the play-mode, score and
half changes with their cycles as GS and the monitor show them, placements, fouls.
--record DIR writes DIR/NAME.json (default results/referee/SERVER/); --compare DIR
compares each trace with DIR/NAME.json (e.g. tests/data/referee-0.7.3) and prints
the first differences per part (gs, monitor, positions); exit status 1 if any part
differs. --monitor-log DIR writes DIR/NAME.log, every monitor message one per line
(what python -m rc3d.referee.counts reads). The stock server needs --stock REF (its refserver build; default $REF)
and the refserver scripts (--tools DIR or $RC3D_STOCK_TOOLS_DIR).
"""
import argparse
import json
import os
import sys

from rc3d.paths import repo_path
from rc3d.referee.run import run_scenario
from rc3d.referee.scenario import ScenarioError, bundled_names, load
from rc3d.referee.session import SessionError
from rc3d.referee.trace import compare, describe


def write_trace(folder, trace):
    os.makedirs(folder, exist_ok=True)
    path = os.path.join(folder, trace["scenario"] + ".json")
    with open(path, "w") as f:
        json.dump(trace, f, indent=1, sort_keys=True)
        f.write("\n")
    return path


def summary(trace):
    first = next(iter(trace["gs"].values()))
    return ", ".join(f"{r['cycle']}:{r['pm']} {r['sl']}:{r['sr']}" for r in first)


def check_against(folder, trace):
    """Prints the comparison with folder/NAME.json; True when every part matches."""
    path = os.path.join(folder, trace["scenario"] + ".json")
    if not os.path.exists(path):
        print(f"    no recording {path}")
        return False
    with open(path) as f:
        expected = json.load(f)
    same = True
    for part, diffs in compare(expected, trace).items():
        print(f"    {part}: {'same' if not diffs else f'{len(diffs)} difference(s)'}")
        for line in describe(diffs):
            print(f"      {line}")
        same = same and not diffs
    return same


def main():
    ap = argparse.ArgumentParser(prog="./run referee", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("names", nargs="+", metavar="NAME")
    ap.add_argument("--server", choices=("lite", "stock"), default="lite")
    ap.add_argument("--tools", help="refserver scripts folder (or $RC3D_STOCK_TOOLS_DIR)")
    ap.add_argument("--stock", help="refserver build dir (REF; default $REF)")
    ap.add_argument("--lite", help="simserver-lite executable (default build/release)")
    ap.add_argument("--record", help="write the traces here")
    ap.add_argument("--compare", help="compare with the traces in this folder")
    ap.add_argument("--monitor-log", help="write each scenario's monitor messages here")
    ap.add_argument("--seed", type=int, default=1)
    a = ap.parse_args()
    names = bundled_names() if a.names == ["all"] else a.names
    try:
        for name in names:
            load(name)  # every file checked before the first server starts
    except ScenarioError as e:
        sys.exit(f"referee: {e}")
    record = a.record or repo_path("results", "referee", a.server)
    if a.monitor_log:
        os.makedirs(a.monitor_log, exist_ok=True)
    all_same = True
    for name in names:
        print(f"==> {name} on {a.server}", flush=True)
        try:
            log = os.path.join(a.monitor_log, name + ".log") if a.monitor_log else None
            trace = run_scenario(name, a.server, monitor_log=log, seed=a.seed, lite_exe=a.lite,
                                 stock_ref=a.stock, tools=a.tools)
        except SessionError as e:
            sys.exit(f"referee: {name}: {e}")
        print(f"    {summary(trace)}")
        print(f"    trace: {write_trace(record, trace)}")
        if a.compare:
            all_same = check_against(a.compare, trace) and all_same
    sys.exit(0 if all_same else 1)


if __name__ == "__main__":
    main()
