#!/usr/bin/python3
"""Runs against a long-lived server, and against a real rcssserver3d when present.

usage: server_runs_test.py BUILD_DIR CASE
cases: reset_unit            the runner's game reset on a fake monitor (no server)
       long_lived_lite       several scenarios in a row against ONE simserver-lite, one
                             of them after the game was put in GameOver
       real_forward_turn     table2-forward and table2-turn on simserver-lite and on the
                             stock rcssserver3d named by RC3D_RCSSSERVER3D: speeds within 5 %
       real_long_lived       ten scenarios in a row against ONE stock rcssserver3d
Exit 0 = pass, 1 = fail, 77 = skipped (RC3D_RCSSSERVER3D not set: ctest SKIP_RETURN_CODE).
"""

import json
import os
import socket
import subprocess
import sys
import tempfile
import time

from rc3d.paths import repo_path
from rc3d.runner.errors import RunnerError
from rc3d.runner.monitor import Monitor
from rc3d.runner.processes import start_server
from rc3d.runner.reset import FULL_STATE_EVERY_S, POLL_S, reset_game
from rc3d.runner.sockets import run_scenario

FILES = os.path.join(os.path.dirname(os.path.abspath(__file__)), "files")
SKIP = 77
GAME_OVER = 12  # monitor play_mode index (protocol.md §9.1)


def check(cond, what):
    if not cond:
        print(f"FAIL: {what}")
        sys.exit(1)
    print(f"ok: {what}")


# ----------------------------------------------------------------- reset (no server)


class FakeMonitor:
    """Stands in for rc3d.runner.monitor.Monitor: the robot leaves after `leaves_after` polls."""

    def __init__(self, leaves_after):
        self.sent, self.polls, self.leaves_after = [], 0, leaves_after
        self.gt_messages, self.key = 0, ("left", 1)

        class Scene:
            full_states = 1
        self.scene = Scene()

    def send(self, *commands):
        self.sent += commands

    def robot_present(self):
        self.polls += 1
        return self.leaves_after is None or self.polls <= self.leaves_after


class FakeClock:
    """The wait's time: it moves only when the wait sleeps."""

    def __init__(self):
        self.now_s = 0.0

    def __call__(self):
        return self.now_s

    def sleep(self, dt_s):
        self.now_s += dt_s


def reset_unit(build):
    del build
    lines = []
    m, clock = FakeMonitor(leaves_after=3), FakeClock()
    waited = reset_game(m, lines.append, timeout_s=5, clock=clock, sleep=clock.sleep)
    check(m.sent[:2] == ["(playMode BeforeKickOff)", "(time 0)"],
          f"the reset sends BeforeKickOff and time 0 first ({m.sent[:2]})")
    check(m.polls == 4, f"it waited until the robot was gone ({m.polls} polls)")
    check(abs(waited - 3 * POLL_S) < 1e-9, f"three polls of waiting ({waited} s)")
    check(lines and "(playMode BeforeKickOff)(time 0)" in lines[0], f"and says so: {lines}")
    stuck, clock = FakeMonitor(leaves_after=None), FakeClock()
    try:
        reset_game(stuck, lines.append, timeout_s=2.5, clock=clock, sleep=clock.sleep)
        check(False, "a robot that never leaves is an error")
    except RunnerError as e:
        check("still on the field" in str(e), f"a robot that never leaves: {e}")
    check(2.5 < clock.now_s < 2.5 + 2 * POLL_S, f"the wait ends at its timeout ({clock.now_s} s)")
    asks = stuck.sent.count("(reqfullstate)")
    check(asks == int(2.5 / FULL_STATE_EVERY_S),
          f"it asks for a full state every {FULL_STATE_EVERY_S:g} s while it waits ({asks})")


def game_over(mon_port):
    """Put the server's game in GameOver, as a clock that ran out does, and wait until
    its monitor stream says so (the next run's reset must come after it)."""
    mon = Monitor("127.0.0.1", mon_port, track_scene=True)
    try:
        mon.send("(playMode GameOver)")
        deadline = time.monotonic() + 30
        while mon.scene.play_mode != GAME_OVER:
            check(time.monotonic() < deadline, "the server reports GameOver within 30 s")
            time.sleep(0.01)
    finally:
        mon.close()


# ----------------------------------------------------------------- simserver-lite


def long_lived_lite(build):
    with tempfile.TemporaryDirectory(prefix="rc3d-long-lived-") as out:
        proc, agent_port, mon_port, _ = start_server(build, out)
        try:
            server = f"127.0.0.1:{agent_port}"
            for i in range(3):
                if i == 2:  # a game whose clock ran out, as after many runs
                    game_over(mon_port)
                r = run_scenario(os.path.join(FILES, "walk-forward-5s.yaml"), build,
                                 os.path.join(out, str(i)), server=server,
                                 monitor_port=mon_port, quiet=True, plots=False)
                check(r["completed"] and r["agent_exit_code"] == 0,
                      f"run {i + 1} against the same simserver-lite completed")
                check(r["displacement_m"] >= 1.0 and r["falls"] == 0,
                      f"run {i + 1} walked ({r['displacement_m']} m, falls {r['falls']})")
                check(abs(r["start_xy_m"][0] + 8.0) < 0.3,
                      f"run {i + 1} started at its own beam pose, not where the last one "
                      f"ended ({r['start_xy_m']})")
        finally:
            proc.terminate()
            proc.wait(timeout=10)


# ----------------------------------------------------------------- real rcssserver3d


def free_port():
    """A port free now. The stock server cannot be told to take port 0 and say which
    it got, so start_real picks ports and tries again when one was taken meanwhile."""
    with socket.socket() as s:
        s.bind(("127.0.0.1", 0))
        return s.getsockname()[1]


def real_binary():
    exe = os.environ.get("RC3D_RCSSSERVER3D")
    if not exe:
        print("SKIP: RC3D_RCSSSERVER3D is not set (name an rcssserver3d 0.7.3 binary, e.g. "
              "RC3D_RCSSSERVER3D=/path/to/install/bin/rcssserver3d)")
        sys.exit(SKIP)
    if not os.access(exe, os.X_OK):
        print(f"FAIL: RC3D_RCSSSERVER3D={exe} is not an executable")
        sys.exit(1)
    return os.path.abspath(exe)


# Settings put before the installed rcssserver3d.rb, as refserver/build.sh makes its
# rcssserver3d_ref.rb: agent sync mode, single-threaded.
SYNC_HEADER = ("$agentSyncMode = true\n$threadedAgentControl = false\n"
               "$serverMultiThreadedMode = false\n")


def start_real(exe, run_dir):
    """The stock server as the refserver tools' start_server.sh starts it: its own
    installed 3D-league script (prefix = the dir above bin/) with sync mode on,
    single-threaded, real time and log recording off, seed 1, loopback ports.
    Returns (process, agent port, monitor port)."""
    prefix = os.path.dirname(os.path.dirname(exe))
    share = os.path.join(prefix, "share", "rcssserver3d")
    try:
        with open(os.path.join(share, "rcssserver3d.rb")) as f:
            main = f.read()
        with open(os.path.join(share, "naosoccersim.rb")) as f:
            nss = f.read()
    except OSError as e:
        print(f"FAIL: {exe}: no installed scripts beside it ({e})")
        sys.exit(1)
    main = main.replace("$enableRealTimeMode = true", "$enableRealTimeMode = false")
    script = os.path.join(run_dir, "rcssserver3d_test.rb")
    with open(script, "w") as f:
        f.write(SYNC_HEADER + main.replace("$recordLogfile = true", "$recordLogfile = false"))
    with open(os.path.join(run_dir, "naosoccersim.rb"), "w") as f:
        # files in the cwd shadow the installed ones (as start_server.sh uses)
        f.write(nss.replace("randomServer.seed(0)", "randomServer.seed(1)"))
    os.makedirs(os.path.join(run_dir, "home"), exist_ok=True)
    env = dict(os.environ, HOME=os.path.join(run_dir, "home"), LD_LIBRARY_PATH=":".join(
        [os.path.join(prefix, "lib", "simspark"), os.path.join(prefix, "lib", "rcssserver3d"),
         os.environ.get("LD_LIBRARY_PATH", "")]))
    for _ in range(5):
        ap, mp = free_port(), free_port()
        log = open(os.path.join(run_dir, "server.log"), "w")
        proc = subprocess.Popen([exe, "--init-script-prefix", os.path.join(prefix, "share",
                                                                            "simspark"),
                                 "--script-path", script, "--agent-port", str(ap),
                                 "--server-port", str(mp)], cwd=run_dir, env=env,
                                stdout=log, stderr=subprocess.STDOUT, stdin=subprocess.DEVNULL)
        if wait_ports(proc, ap, mp):
            return proc, ap, mp
        stop_real(proc)
    print(f"FAIL: {exe} did not open its ports (see {run_dir}/server.log)")
    sys.exit(1)


def wait_ports(proc, *ports, timeout_s=30):
    deadline = time.time() + timeout_s
    while time.time() < deadline and proc.poll() is None:
        try:
            for p in ports:
                socket.create_connection(("127.0.0.1", p), timeout=0.5).close()
            return True
        except OSError:
            time.sleep(0.2)
    return False


def stop_real(proc):
    if proc.poll() is None:
        proc.send_signal(2)  # SIGINT: the server's clean exit
        try:
            proc.wait(timeout=10)
        except subprocess.TimeoutExpired:
            proc.kill()
            proc.wait()


def bundled(name):
    return repo_path("scenarios", "files", f"{name}.yaml")


def metric_of(r):
    return r.get("speed_mps") if r.get("speed_mps") is not None else r.get("turn_dps")


def real_forward_turn(build):
    exe = real_binary()
    with tempfile.TemporaryDirectory(prefix="rc3d-real-server-") as out:
        proc, ap, mp = start_real(exe, out)
        try:
            for name in ("table2-forward", "table2-turn"):
                lite = run_scenario(bundled(name), build, os.path.join(out, "lite"),
                                    quiet=True, plots=False)
                real = run_scenario(bundled(name), build, os.path.join(out, "real"),
                                    server=f"127.0.0.1:{ap}", monitor_port=mp,
                                    quiet=True, plots=False)
                a, b = metric_of(lite), metric_of(real)
                print(json.dumps({"scenario": name, "simserver-lite": a, "rcssserver3d": b,
                                  "position_source_real": real.get("position_source")}))
                for label, r in (("simserver-lite", lite), ("rcssserver3d", real)):
                    check(r["completed"] and r["falls"] == 0 and metric_of(r) is not None,
                          f"{name} on {label}: completed, no fall, a figure ({metric_of(r)})")
                check(real["position_source"].startswith("the monitor's scene graph"),
                      "real server positions from its scene graph")
                check(abs(a - b) <= 0.05 * max(a, b),
                      f"{name}: {a} (simserver-lite) and {b} (rcssserver3d) within 5 %")
        finally:
            stop_real(proc)


def real_long_lived(build):
    exe = real_binary()
    with tempfile.TemporaryDirectory(prefix="rc3d-real-long-lived-") as out:
        proc, ap, mp = start_real(exe, out)
        try:
            for i in range(10):
                if i == 5:  # the clock ran out between runs, as it did before the reset
                    game_over(mp)
                r = run_scenario(os.path.join(FILES, "walk-forward-5s.yaml"), build,
                                 os.path.join(out, str(i)), server=f"127.0.0.1:{ap}",
                                 monitor_port=mp, quiet=True, plots=False)
                check(r["completed"] and r["agent_exit_code"] == 0 and r["falls"] == 0 and
                      (r.get("displacement_m") or 0) >= 1.0,
                      f"run {i + 1}/10 against one rcssserver3d: completed, "
                      f"{r.get('displacement_m')} m, falls {r.get('falls')}")
                check(abs(r["start_xy_m"][0] + 8.0) < 0.3,
                      f"run {i + 1} started at its beam pose ({r['start_xy_m']})")
        finally:
            stop_real(proc)


CASES = {f.__name__: f for f in (reset_unit, long_lived_lite, real_forward_turn,
                                 real_long_lived)}

if __name__ == "__main__":
    if len(sys.argv) != 3 or sys.argv[2] not in CASES:
        print(__doc__)
        sys.exit(2)
    CASES[sys.argv[2]](sys.argv[1])
