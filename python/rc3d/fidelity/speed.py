"""simserver-lite's speed as a multiple of the stock rcssserver3d's, side by side.

    ./run fidelity speed --stock REF [--tools DIR] [--runs 3] [--exe EXE] [NAME ...]

For each stock recording NAME (default: fall beam_walk beam_repeat) and each run, replays
its command stream through timed_agent.py (an instant client: it answers every message at
once) into a fresh stock server (`REF_SEED=7 REF_GROUND_TRUTH=1 start_server.sh`) and into
a fresh `simserver-lite --sync --ground-truth-in-see --seed 7`, alternating (both started
as closed_loop.py starts them), and prints a markdown
table: wall ms per cycle (median of the runs) on each, real-time factors, and the ratio.
The agent's round trip is included on both sides, as an agent sees it. The refserver
scripts (start_server.sh, stop_server.sh) are in --tools DIR or $RC3D_STOCK_TOOLS_DIR.
"""
import argparse
import os
import re
import statistics
import subprocess
import sys
import time

from rc3d.fidelity.stock import LITE_EXE, LiteServer, StockServer, tools_dir
from rc3d.paths import module_command, python_env, repo_path

DATA = repo_path("tests", "data", "rcssserver3d-0.7.3")


def timed(port, name):
    out = subprocess.run(module_command("rc3d.fidelity.timed_agent", port,
                                        os.path.join(DATA, name + ".first.txt"),
                                        os.path.join(DATA, name + ".sent.txt")),
                         capture_output=True, text=True, timeout=600, env=python_env())
    m = re.search(r"([0-9.]+) ms per cycle", out.stdout)
    if out.returncode != 0 or not m:
        raise SystemExit(f"speed.py: timed_agent.py failed on {name}: {out.stderr.strip()}")
    return float(m.group(1))


def stock_run(ref, tools, name):
    server = StockServer(ref, tools, 7, 3760, 3860)
    try:
        return timed(server.ports[0], name)
    finally:
        server.stop()


def lite_run(exe, name):
    server = LiteServer(exe, 7)
    try:
        return timed(server.ports[0], name)
    finally:
        server.stop()


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--stock", required=True, metavar="REF", help="the refserver build dir")
    ap.add_argument("--tools", help="the refserver scripts (start_server.sh, stop_server.sh); "
                    "default $RC3D_STOCK_TOOLS_DIR")
    ap.add_argument("--runs", type=int, default=3)
    ap.add_argument("--exe", default=LITE_EXE)
    ap.add_argument("names", nargs="*", default=["fall", "beam_walk", "beam_repeat"])
    a = ap.parse_args()
    a.tools = tools_dir(a.tools, "speed.py")
    if not os.path.exists(a.exe):
        raise SystemExit(f"speed.py: missing {a.exe} (./run build)")
    print(f"# {time.strftime('%Y-%m-%d %H:%M UTC', time.gmtime())}, load "
          f"{os.getloadavg()[0]:.2f}, {a.runs} runs each, medians")
    print("| stream | stock ms per cycle | simserver-lite ms per cycle | stock × real time | "
          "simserver-lite × real time | ratio |")
    print("|---|---|---|---|---|---|")
    for name in a.names:
        stock, lite = [], []
        for _ in range(a.runs):
            stock.append(stock_run(a.stock, a.tools, name))
            lite.append(lite_run(a.exe, name))
        s, l = statistics.median(stock), statistics.median(lite)
        print(f"| {name} | {s:.2f} | {l:.2f} | {20 / s:.0f}× | {20 / l:.0f}× | {s / l:.2f}× |")
    return 0


if __name__ == "__main__":
    sys.exit(main())
