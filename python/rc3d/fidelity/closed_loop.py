"""One agent, live, on the stock rcssserver3d and on simserver-lite, run after run: does it
walk as far, turn as much and fall as often on both?

    ./run fidelity closed_loop --out DIR (--ut REF | --agent 'CMD {port}') [--stock REF]
                   [--tools DIR] [--lite EXE] [--runs N] [--count C] [--kickoff-after K]
                   [--ball K:DX:DY ...]

A replay sends the recorded commands whatever the robot does, so a walk that is chaotic
(a foot that lands a micrometre elsewhere) ends elsewhere even on the stock server itself.
Here the agent closes the loop as in a game. Each run starts a fresh server with seed i
(stock: `start_server.sh` with REF_GROUND_TRUTH=1 REF_SEED=i; simserver-lite: --sync
--ground-truth-in-see --seed i), puts `beam_shim.py` between it and the agent (the kick-off
after message K, the ball placed relative to the robot, every server message logged),
stops after C messages and measures the path with `path.py` (camera ground truth in See).

`--ut REF` runs the UT Austin Villa base agent built by the refserver `build.sh`
through its `run_ut_agent.sh` (unum 1, type 0, its stock behaviour: beams in every cycle
for 2.25 s, then goes for the ball). `--agent` runs any command, `{port}` standing for
the agent port. The refserver scripts (start_server.sh, stop_server.sh,
run_ut_agent.sh) are in --tools DIR or $RC3D_STOCK_TOOLS_DIR.

Writes DIR/SERVER-i.txt (the logs), DIR/runs.json and DIR/table.md.
"""
import argparse
import json
import os
import shlex
import statistics
import subprocess
import sys
import time
from pathlib import Path

from rc3d.fidelity import path as log_path
from rc3d.fidelity.stock import LITE_EXE, LiteServer, StockServer, tools_dir
from rc3d.paths import module_command, python_env

DEFAULT_BALLS = ["150:2.5:0", "400:-0.7:0", "550:0:0.7", "700:0:-0.7", "850:-2:1", "1100:1.5:-1.5"]


def ut_command(ref, tools):
    """The refserver's run_ut_agent.sh (unum 1, type 0, the stock behaviour)."""
    exe = Path(ref) / "src" / "utaustinvilla3d" / "build" / "agentspark"
    if not exe.exists():
        raise SystemExit(f"closed_loop.py: no UT agent at {exe} (build it with the refserver "
                         "build.sh)")
    return f"{tools / 'run_ut_agent.sh'} {{port}}", None, {"REF": str(ref)}


def start_shim(shim_args):
    """beam_shim on a port the kernel picks -> (process, its port)."""
    shim = subprocess.Popen(module_command("rc3d.fidelity.beam_shim", "--listen", "0",
                                           *shim_args),
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True,
                            env=python_env())
    words = shim.stdout.readline().split()
    if words[-1:] and words[-1].isdigit():
        return shim, int(words[-1])
    shim.kill()
    shim.wait()
    raise SystemExit("closed_loop.py: beam_shim did not say its port")


def one_run(a, kind, seed, agent_cmd, agent_cwd, agent_env):
    log = Path(a.out) / f"{kind}-{seed}.txt"
    server = (StockServer(a.stock, a.tools, seed, a.stock_port, a.stock_port + 100)
              if kind == "stock" else LiteServer(a.lite, seed))
    shim_args = ["--server-port", str(server.ports[0]), "--trainer-port", str(server.ports[1]),
                 "--no-repeat", "--kickoff-after", str(a.kickoff_after),
                 "--kickoff", "(playMode PlayOn)", "--log", str(log), "--count", str(a.count)]
    for b in a.ball:
        shim_args += ["--ball", b]
    t0 = time.monotonic()
    shim = agent = None
    try:
        shim, shim_port = start_shim(shim_args)
        agent = subprocess.Popen(shlex.split(agent_cmd.format(port=shim_port)), cwd=agent_cwd,
                                 env=dict(os.environ, **agent_env), stdout=subprocess.DEVNULL,
                                 stderr=subprocess.DEVNULL)
        shim.wait(timeout=a.timeout)
    except subprocess.TimeoutExpired:
        print(f"  {kind} seed {seed}: no end after {a.timeout} s", file=sys.stderr)
    finally:
        wall_s = time.monotonic() - t0
        for p in (agent, shim):
            if p is not None and p.poll() is None:
                p.kill()
                p.wait()
        server.stop()
    try:
        samples = log_path.read_path(str(log))
    except SystemExit as e:
        print(f"  {kind} seed {seed}: {e}", file=sys.stderr)
        return None
    with open(log, "rb") as f:
        messages = sum(1 for _ in f)
    return {"server": kind, "seed": seed, "messages": messages, "wall_s": wall_s,
            "motion": log_path.motion_summary(samples, a.kickoff_after),
            "end": log_path.end_state(samples)}


def table(runs, kinds):
    rows = ["| server | runs | walked m (median, min-max) | forward / backward / left / right m "
            "(medians) | turned deg (median) | runs with a fall | falls | wall ms per cycle "
            "(median) |", "|---|---|---|---|---|---|---|---|"]
    for kind in kinds:
        rs = [r for r in runs if r and r["server"] == kind]
        if not rs:
            continue
        med = lambda key: statistics.median(r["motion"][key] for r in rs)  # noqa: E731
        walked = [r["motion"]["walked_m"] for r in rs]
        rows.append(
            f"| {kind} | {len(rs)} | {med('walked_m'):.2f} ({min(walked):.2f}-{max(walked):.2f}) | "
            f"{med('forward_m'):.2f} / {med('backward_m'):.2f} / {med('left_m'):.2f} / "
            f"{med('right_m'):.2f} | {med('turned_deg'):.0f} | "
            f"{sum(1 for r in rs if r['motion']['falls'])} | "
            f"{sum(r['motion']['falls'] for r in rs)} | "
            f"{1000 * statistics.median(r['wall_s'] / max(r['messages'], 1) for r in rs):.2f} |")
    return "\n".join(rows) + "\n"


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--out", required=True)
    who = ap.add_mutually_exclusive_group(required=True)
    who.add_argument("--ut", metavar="REF", help="the UT base agent of this refserver build")
    who.add_argument("--agent", help="agent command line, {port} = the agent port")
    ap.add_argument("--agent-cwd", default=None)
    ap.add_argument("--stock", metavar="REF", help="also run the stock server of this build")
    ap.add_argument("--tools", help="the refserver scripts (start_server.sh, stop_server.sh, "
                    "run_ut_agent.sh); default $RC3D_STOCK_TOOLS_DIR")
    ap.add_argument("--lite", default=LITE_EXE)
    ap.add_argument("--runs", type=int, default=5)
    ap.add_argument("--first-seed", type=int, default=1)
    ap.add_argument("--count", type=int, default=1300, help="messages per run")
    ap.add_argument("--kickoff-after", type=int, default=150)
    ap.add_argument("--ball", action="append", default=None, metavar="K:DX:DY",
                    help=f"ball placements (default {' '.join(DEFAULT_BALLS)})")
    ap.add_argument("--stock-port", type=int, default=3740,
                    help="the stock server's agent port (its monitor port: +100)")
    ap.add_argument("--timeout", type=float, default=300.0, help="seconds per run at most")
    a = ap.parse_args()
    a.ball = a.ball or DEFAULT_BALLS
    if a.runs < 1 or a.count < 2:
        raise SystemExit("closed_loop.py: --runs must be at least 1 and --count at least 2")
    if not Path(a.lite).exists():
        raise SystemExit(f"closed_loop.py: no simserver-lite at {a.lite} (./run build)")
    if a.stock or a.ut:
        a.tools = tools_dir(a.tools, "closed_loop.py",
                            (("start_server.sh", "stop_server.sh") if a.stock else ()) +
                            (("run_ut_agent.sh",) if a.ut else ()))
    if a.ut:
        agent_cmd, agent_cwd, agent_env = ut_command(a.ut, a.tools)
    else:
        if "{port}" not in a.agent:
            raise SystemExit("closed_loop.py: --agent needs {port} where the port goes")
        agent_cmd, agent_cwd, agent_env = a.agent, a.agent_cwd, {}
    Path(a.out).mkdir(parents=True, exist_ok=True)
    kinds = (["stock"] if a.stock else []) + ["lite"]
    runs = []
    for seed in range(a.first_seed, a.first_seed + a.runs):
        for kind in kinds:
            r = one_run(a, kind, seed, agent_cmd, agent_cwd, agent_env)
            runs.append(r)
            if r:
                m = r["motion"]
                print(f"{kind:5s} seed {seed}: walked {m['walked_m']:.2f} m, turned "
                      f"{m['turned_deg']:.0f} deg, {m['falls']} falls, "
                      f"{'upright' if r['end']['upright'] else 'fallen'} at the end, "
                      f"{r['wall_s']:.1f} s", flush=True)
    with open(Path(a.out) / "runs.json", "w", encoding="utf-8") as f:
        json.dump(runs, f, indent=2)
    text = table(runs, kinds)
    (Path(a.out) / "table.md").write_text(text, encoding="utf-8")
    print(text)
    return 0 if all(runs) else 1


if __name__ == "__main__":
    sys.exit(main())
