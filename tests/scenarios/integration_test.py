#!/usr/bin/python3
"""Integration tests over real sockets: rc3d-agent + simserver-lite (ctest label scenario).

usage: integration_test.py BUILD_DIR CASE
cases: walk_forward, stop_stands, return_to_start, scene_graph, scene_graph_capture,
       episode_matches_sockets,
       bad_scenario, unreachable_server, server_dies,
       malformed_message
Exit 0 = pass; a failure prints what was expected and what happened.
"""

import atexit
import json
import math
import os
import shutil
import socket
import subprocess
import sys
import tempfile
import threading
import time

from rc3d import wire
from rc3d.paths import repo_path
from rc3d.runner.agent_log import missing_columns
from rc3d.runner.csvio import read_csv, read_header
from rc3d.runner.episode import run_episode
from rc3d.runner.errors import RunnerError
from rc3d.runner.monitor import Monitor
from rc3d.runner.processes import start_server
from rc3d.runner.scene import SceneTracker
from rc3d.runner.sockets import run_scenario

FILES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "files")
CAPTURES = os.environ.get("RC3D_SHARED_DATA_DIR", repo_path("tests", "data", "rcssserver3d"))


def check(cond, what):
    if not cond:
        print(f"FAIL: {what}")
        sys.exit(1)
    print(f"ok: {what}")


def scratch_dir():
    """A folder of the kernel's naming, removed when the test exits (pass or fail)."""
    path = tempfile.mkdtemp(prefix="rc3d-scenario-test-")
    atexit.register(shutil.rmtree, path, ignore_errors=True)
    return path


def run(build, name):
    out = scratch_dir()
    r = run_scenario(os.path.join(FILES, name), build, out, quiet=True, plots=False)
    print(json.dumps({k: r.get(k) for k in (
        "completed", "agent_exit_code", "agent_error", "motion", "falls", "displacement_m",
        "distance_m", "stand_at_end", "think_time_ms")}, indent=1))
    return r


def walk_forward(build):
    r = run(build, "walk-forward-5s.yaml")
    check(r["agent_exit_code"] == 0 and r["completed"], "the agent ran the scenario to its end")
    check(r["position_source"].startswith("ground truth"), "positions from ground truth")
    check(r["falls"] == 0, f"no fall (falls = {r['falls']})")
    check(r["displacement_m"] >= 1.0, f"covered >= 1 m ({r['displacement_m']} m)")


def stop_stands(build):
    r = run(build, "walk-then-stop.yaml")
    check(r["agent_exit_code"] == 0 and r["completed"], "the agent ran the scenario to its end")
    check(r["falls"] == 0, f"no fall (falls = {r['falls']})")
    check(r["displacement_m"] > 0.3, f"it walked before the stop ({r['displacement_m']} m)")
    s = r.get("stand_at_end") or {}
    check(s.get("stable") is True, f"stable stand in the last second after the stop ({s})")


def return_to_start(build):
    """go_to_start closes the loop on the agent's own position, from its localiser
    alone (no ground truth in See): it must end within 0.15 m of where it started,
    and the localiser must have known where it was while walking (RMS <= 0.10 m and
    <= 3 deg against ground truth, the issue's bar). It stops on arriving within
    0.04 m; the steps the walk has already committed then carry it on by a few
    centimetres (0.04-0.08 m measured for paper-scenario-1, seeds 1-6)."""
    r = run_scenario(os.path.join(FILES, "out-and-back.yaml"), build, scratch_dir(),
                     quiet=True, plots=False)
    loc = (r.get("localisation") or {}).get("estimate_walking") or {}
    odo = (r.get("localisation") or {}).get("odometry") or {}
    print({k: r.get(k) for k in ("completed", "falls", "distance_m", "final_position_error_m",
                                 "agent_position_source")}, loc, odo)
    check(r["agent_exit_code"] == 0 and r["completed"], "the agent ran the scenario to its end")
    check("localiser" in r["agent_position_source"], "the agent used its own localiser")
    check(r["falls"] == 0, f"no fall (falls = {r['falls']})")
    check(r["distance_m"] > 1.5, f"it walked out and back ({r['distance_m']} m path)")
    check(r["final_position_error_m"] <= 0.15,
          f"back within 0.15 m of the start ({r['final_position_error_m']} m)")
    check(loc.get("samples", 0) > 100 and loc["rms_m"] <= 0.10 and loc["rms_deg"] <= 3.0,
          f"localisation while walking: {loc.get('rms_m')} m, {loc.get('rms_deg')} deg RMS")
    check(odo.get("max_m", 0) > loc.get("max_m", 1),
          f"the localiser beat its own odometry (max {loc.get('max_m')} vs {odo.get('max_m')} m)")


def scene_graph(build):
    """Positions from the monitor's scene graph (for servers without rc3dGT) agree with
    simserver-lite's ground truth while the robot walks."""
    out = scratch_dir()
    r = run_scenario(os.path.join(FILES, "walk-forward-5s.yaml"), build, out, quiet=True,
                     plots=False, track_scene=True)
    base = os.path.join(out, "walk-forward-5s")
    gt = read_csv(os.path.join(base, "ground_truth.csv"))
    sc = read_csv(os.path.join(base, "scene_graph.csv"))
    check(len(sc) > 100, f"scene-graph samples while running ({len(sc)})")
    worst, worst_yaw, matched = 0.0, 0.0, 0
    for s in sc:
        g = min(gt, key=lambda g: abs(g["t_s"] - s["t_s"]))
        if abs(g["t_s"] - s["t_s"]) > 0.011:
            continue
        matched += 1
        worst = max(worst, math.hypot(g["torso_x_m"] - s["torso_x_m"],
                                      g["torso_y_m"] - s["torso_y_m"]))
        worst_yaw = max(worst_yaw, abs(math.remainder(g["yaw_rad"] - s["yaw_rad"], 2 * math.pi)))
    check(matched > 0.9 * len(sc), f"game clock since PlayOn matches ({matched}/{len(sc)})")
    check(r["displacement_m"] > 0.5, f"the robot moved ({r['displacement_m']} m)")
    check(worst < 0.02, f"torso position within 2 cm of ground truth ({worst:.4f} m)")
    check(worst_yaw < math.radians(1), f"heading within 1 deg ({math.degrees(worst_yaw):.3f} deg)")


def scene_graph_capture(build):
    """The real server's monitor capture: the robot of moving.txt, beamed to (-5, 0, 0)."""
    capture = os.path.join(CAPTURES, "monitor.txt")
    check(os.path.exists(capture), f"capture {capture} exists")
    t = SceneTracker("left", 1)
    poses = []
    for line in open(capture):
        check(t.feed(line.strip()), "every monitor message parses")
        if t.torso():
            poses.append(t.torso())
    check(t.errors == 0, "updates follow the full state's tree")
    check(len(poses) >= 5, f"the robot is found once it has its team materials ({len(poses)})")
    x, y, z, yaw = poses[-1]
    check(abs(x + 5) < 0.1 and abs(y) < 0.1, f"at the beam position (-5, 0): ({x:.3f}, {y:.3f})")
    check(0.3 < z < 0.45, f"torso height of a standing NAO ({z:.3f} m)")
    check(abs(yaw) < math.radians(12), f"facing +x within the beam noise ({math.degrees(yaw):.1f} deg)")


def agent(build, *args, timeout=30):
    exe = os.path.join(build, "agent", "rc3d-agent")
    t0 = time.time()
    p = subprocess.run([exe, *args], capture_output=True, text=True, timeout=timeout)
    return p.returncode, p.stderr, time.time() - t0


def bad_scenario(build):
    path = os.path.join(FILES, "bad-speed.yaml")
    rc, err, _ = agent(build, "--scenario", path, "--port", "1")
    print(err.strip())
    check(rc == 2, f"exit code 2 for a bad scenario file (got {rc})")
    check(f"{path}:5:" in err, "the message names the file and line 5")
    check("vx_mps" in err and "outside" in err, "the message gives the reason")
    rc, err, _ = agent(build, "--scenario", "no-such-scenario")
    check(rc == 2 and "no such scenario" in err, "an unknown scenario name is a clear error")
    bad_params = os.path.join(scratch_dir(), "walk.yaml")
    with open(bad_params, "w") as f:
        f.write("planner:\n  step_period_s: 30\n")
    rc, err, _ = agent(build, "--walk-params", bad_params, "--port", "1")
    print(err.strip())
    check(rc == 2 and "walk" in err and "walk.yaml" in err,
          "a bad walk parameter file is a clear error naming the file")


def unreachable_server(build):
    # A port the kernel gave this socket, bound and not listening: a connection to it
    # is refused for as long as the socket is held (no other program can take it).
    closed = socket.socket()
    closed.bind(("127.0.0.1", 0))
    rc, err, took = agent(build, "--port", str(closed.getsockname()[1]), "--scenario", "forward")
    closed.close()
    print(err.strip())
    check(rc == 1, f"exit code 1 when nothing listens (got {rc})")
    check("cannot connect" in err, "the message says it cannot connect")
    # A server that accepts but never answers: the read timeout ends the run.
    lsock = socket.socket()
    lsock.bind(("127.0.0.1", 0))
    lsock.listen(1)
    port = lsock.getsockname()[1]
    rc, err, took = agent(build, "--port", str(port), "--scenario", "forward",
                          "--read-timeout-ms", "500")
    lsock.close()
    print(err.strip())
    check(rc == 1, f"exit code 1 for a silent server (got {rc})")
    check("no message from the server" in err, "the message says the server went silent")
    check(took < 10, f"no hang ({took:.1f} s)")


def wait_robot_on_field(mon_port, agent, timeout_s=30):
    """Until the server's ground truth shows the agent's robot (it has connected and
    been built), or the agent exited; False after timeout_s."""
    mon = Monitor("127.0.0.1", mon_port)
    mon.key = ("left", 1)
    try:
        mon.send("(rc3dGroundTruth on)")
        deadline = time.monotonic() + timeout_s
        while not (mon.gt_messages and mon.robot_present()):
            if agent.poll() is not None or time.monotonic() > deadline:
                return False
            time.sleep(0.01)
        return True
    finally:
        mon.close()


def server_dies(build):
    proc, aport, mport, _ = start_server(build, scratch_dir())
    exe = os.path.join(build, "agent", "rc3d-agent")
    a = subprocess.Popen([exe, "--port", str(aport), "--sync", "--scenario", "forward",
                          "--read-timeout-ms", "2000"], stderr=subprocess.PIPE, text=True)
    # Connected, built, waiting for the kick-off (nobody kicks off): then the server dies.
    on_field = wait_robot_on_field(mport, a)
    proc.kill()
    proc.wait()
    try:
        _, err = a.communicate(timeout=15)
    except subprocess.TimeoutExpired:
        a.kill()
        check(False, "the agent exits when the server dies")
    print(err.strip())
    check(on_field, "the agent's robot was on the field before the server died")
    check(a.returncode == 1, f"exit code 1 when the server dies (got {a.returncode})")
    check("closed" in err or "no message" in err, "the message says the server is gone")


def malformed_message(build):
    """A fake server replays the real server's standing capture (sync-mode style, one
    percept per reply), switches to PlayOn, and sends one truncated message: the agent
    reports it, counts it, keeps its last good state and finishes the scenario."""
    capture = os.path.join(CAPTURES, "standing.txt")
    check(os.path.exists(capture), f"capture {capture} exists")
    lines = [l.rstrip("\n") for l in open(capture) if l.startswith("(")]
    lsock = socket.socket()
    lsock.bind(("127.0.0.1", 0))
    lsock.listen(1)
    port = lsock.getsockname()[1]
    replies = []

    def serve():
        conn, _ = lsock.accept()
        conn.settimeout(30)  # a guard against a hang only: the agent answers at once
        try:
            replies.append(wire.recv_frame(conn).decode())  # scene
            for i, line in enumerate(lines):
                if i >= 50:
                    line = line.replace("(pm BeforeKickOff)", "(pm PlayOn)")
                if i == 100:
                    line = line[:len(line) // 2]  # cut off mid-way: malformed
                wire.send_frame(conn, line)
                replies.append(wire.recv_frame(conn).decode())
        except (OSError, EOFError):
            pass
        conn.close()

    t = threading.Thread(target=serve, daemon=True)
    t.start()
    summary = os.path.join(scratch_dir(), "summary.json")
    rc, err, took = agent(build, "--port", str(port), "--sync", "--scenario",
                          os.path.join(FILES, "stand-2s.yaml"), "--summary", summary)
    lsock.close()
    print(err.strip())
    s = json.load(open(summary))
    check(rc == 0 and s["completed"], f"the scenario completed (exit {rc})")
    check(s["malformed_messages"] == 1, f"one malformed message counted ({s['malformed_messages']})")
    check("malformed message" in err, "the agent says so")
    check(s["falls"] == 0, "no fall detected on the real standing capture")
    check(replies and replies[0].startswith("(scene rsg/agent/nao/nao.rsg)"), "scene first")
    check(any(r and r.startswith("(init (unum 1)(teamname rc3d))") for r in replies), "init sent")
    check(any(r and "(beam -5" in r for r in replies), "beam to the scenario's start pose")
    check(all(r.endswith("(syn)") for r in replies if r), "every reply ends with (syn)")
    check(len(replies) >= 150, f"a reply to every percept, the malformed one included "
          f"({len(replies)} replies)")


def kickoff_cycle(server_log):
    """The cycle whose StartCycle ran the runner's (kickOff Left)(playMode PlayOn)."""
    rows = read_csv(server_log)
    return next(int(r["cycle"]) for r in rows if r["play_mode"] == "PlayOn")


def episode(build, scenario, out, seed, kick=None):
    cmd = [os.path.join(build, "optimize", "rc3d-episode"), "--scenario", scenario,
           "--seed", str(seed), "--out", out]
    if kick is not None:
        cmd += ["--kickoff-cycle", str(kick)]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=120)
    print(proc.stdout.strip())
    check(proc.returncode == 0, f"rc3d-episode ran the scenario (exit {proc.returncode}: "
          f"{proc.stderr.strip()[-300:]})")
    with open(os.path.join(out, "server_log.csv")) as f:
        return f.read().splitlines()


def episode_matches_sockets(build):
    """rc3d-episode (one process) gives the ground-truth trajectory of ./run scenario
    (agent and simserver-lite over TCP) for the same seed and parameters, cycle for
    cycle, byte for byte, once the kick-off cycle (wall-clock dependent over
    sockets) is the same."""
    name = os.path.join(FILES, "walk-then-stop.yaml")
    out = scratch_dir()
    r = run_scenario(name, build, out, quiet=True, plots=False, seed=3)
    check(r["completed"] and r["falls"] == 0, "the socket run completed without a fall")
    sock = open(os.path.join(out, "walk-then-stop", "server_log.csv")).read().splitlines()
    kick = kickoff_cycle(os.path.join(out, "walk-then-stop", "server_log.csv"))
    mine = episode(build, name, os.path.join(out, "episode"), 3, kick)
    check(len(mine) > 300, f"the episode logged the whole run ({len(mine) - 1} cycles)")
    first = next((i for i, (a, b) in enumerate(zip(sock, mine)) if a != b), None)
    check(first is None, "every cycle's ground truth equals the socket run's"
          + ("" if first is None else f" (first difference at line {first + 1}:\n"
             f"  sockets {sock[first]}\n  episode {mine[first]})"))
    check(len(sock) >= len(mine), "the socket run lasted at least as long")
    moved = [r["torso_x"] for r in read_csv(os.path.join(out, "episode", "server_log.csv"))]
    check(max(moved) - min(moved) > 0.3, "the robot walked (torso x changed by > 0.3 m)")
    missing = missing_columns(read_header(os.path.join(out, "episode", "agent.csv")))
    check(not missing, f"the agent's log has every column the package reads (missing: {missing})")
    other = episode(build, name, os.path.join(out, "episode-seed4"), 4, kick)
    check(other[1:] != mine[1:], "another seed (beam and vision noise) gives another trajectory")
    r2 = run_episode(name, build, os.path.join(out, "report"), seed=3, plots=False, quiet=True,
                     kickoff_cycle=kick)
    for key in ("displacement_m", "distance_m", "falls"):
        check(r2[key] == r[key], f"the in-process report has the socket run's {key} "
              f"({r2[key]} vs {r[key]})")


CASES = {f.__name__: f for f in (walk_forward, stop_stands, return_to_start, scene_graph,
                                 scene_graph_capture, bad_scenario, unreachable_server,
                                 server_dies, malformed_message, episode_matches_sockets)}

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[2] not in CASES:
        print(__doc__)
        sys.exit(2)
    try:
        CASES[sys.argv[2]](sys.argv[1])
    except RunnerError as e:
        print(f"FAIL: {e}")
        sys.exit(1)
