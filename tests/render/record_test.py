"""simserver-lite --record end to end: two rc3d-agents and the scripted trainer session
(trainer_session.py) against simserver-lite in sync mode, with ./run render watching
the live monitor port meanwhile. The --record file must be a game log as the stock
logger writes it (a message per line, a full state first and at least every 15
lines, one line per 0.2 s of game clock), and its frames must say what happened, as
the live stream's frames do.

  record_test.py BUILD_DIR     (ctest, label scenario)
"""

import csv
import os
import re
import shutil
import signal
import subprocess
import sys
import tempfile
import time
import unittest

from rc3d.runner.scene import MonitorView

BUILD = None
HERE = os.path.dirname(os.path.abspath(__file__))


def start_server(record):
    exe = os.path.join(BUILD, "simserver-lite", "simserver-lite")
    proc = subprocess.Popen([exe, "--agent-port", "0", "--monitor-port", "0", "--sync",
                             "--seed", "1", "--sync-timeout", "20", "--record", record],
                            stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
    m = re.search(r"agent port (\d+) monitor port (\d+)", proc.stdout.readline())
    if not m:
        proc.kill()
        raise AssertionError("simserver-lite printed no ports line")
    return proc, int(m.group(1)), int(m.group(2))


def agent(port, team):
    exe = os.path.join(BUILD, "agent", "rc3d-agent")
    return subprocess.Popen([exe, "--port", str(port), "--team", team, "--unum", "1", "--sync",
                             "--scenario", "forward", "--quiet", "--kickoff-timeout-s", "60"],
                            stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)


def rows_of(folder):
    with open(os.path.join(folder, "frames.csv")) as f:
        return {r["game_time_s"]: r for r in csv.DictReader(f)}


class RecordAndRender(unittest.TestCase):
    @classmethod
    def setUpClass(cls):
        cls.dir = tempfile.mkdtemp(prefix="render-record-")
        cls.log = os.path.join(cls.dir, "game.log")
        server, ap, mp = start_server(cls.log)
        procs = []
        try:
            env = dict(os.environ)
            # The live render stops by itself at --to (game time 11 s).
            live = subprocess.Popen([sys.executable, "-m", "rc3d.render", f"127.0.0.1:{mp}",
                                     "--png", "--from", "0", "--to", "11", "--out",
                                     os.path.join(cls.dir, "live")], env=env,
                                    stderr=subprocess.PIPE, text=True)
            procs.append(live)
            # The game starts with the first agent (sync mode): only once the live
            # render is connected, so that it sees the game from its first cycle.
            first = live.stderr.readline()
            if "connected to the monitor port" not in first:
                raise AssertionError(f"the live render did not connect: {first}")
            procs += [agent(ap, "Alpha")]
            time.sleep(0.5)
            procs += [agent(ap, "Beta")]
            session = subprocess.run([sys.executable, os.path.join(HERE, "trainer_session.py"),
                                      "--port", str(mp), "--timeout", "150"],
                                     capture_output=True, text=True, timeout=180)
            cls.session = session
            cls.live_err = live.communicate(timeout=60)[1]
            cls.live_code = live.returncode
        finally:
            for p in procs:
                if p.poll() is None:
                    p.kill()
                    p.wait()
            server.send_signal(signal.SIGINT)
            server.wait(timeout=20)
            server.stdout.close()

    @classmethod
    def tearDownClass(cls):
        shutil.rmtree(cls.dir, ignore_errors=True)

    def test_session_ran(self):
        self.assertEqual(self.session.returncode, 0, self.session.stdout + self.session.stderr)

    def test_the_log_is_a_stock_format_game_log(self):
        with open(self.log) as f:
            lines = f.read().split("\n")
        self.assertEqual(lines[-1], "", "every line ends with a newline")
        lines = lines[:-1]
        self.assertTrue(lines[0].startswith("((FieldLength 30)(FieldWidth 20)"))
        view, since_full, times = MonitorView(), None, []
        for n, line in enumerate(lines, 1):
            view.feed(line)  # raises if a line is not a monitor message
            full = "(RSG 0 1)" in line
            since_full = 0 if full else since_full + 1
            self.assertLess(since_full, 15, f"line {n}: a full state at least every 15 lines")
            if view.game.play_mode not in (None, 0):  # the clock runs from the kick-off
                times.append(view.game.time_s)
        self.assertEqual(view.mismatches, 0, "updates follow the full states' trees")
        steps = {round(b - a, 3) for a, b in zip(times[1:], times[2:])}
        self.assertEqual(steps, {0.2}, "a line every 10 cycles")
        self.assertEqual(view.game.score_left, 1)

    def test_frames_of_the_log_say_what_happened(self):
        out = os.path.join(self.dir, "from-log")
        proc = subprocess.run([sys.executable, "-m", "rc3d.render", self.log, "--png", "--from",
                               "0", "--to", "11", "--out", out], capture_output=True, text=True)
        self.assertEqual(proc.returncode, 0, proc.stderr)
        rows = rows_of(out)
        self.assertEqual(len(rows), 56)  # 0 .. 11 s at 5 fps
        six = rows["6.000"]
        self.assertEqual((six["team_left"], six["team_right"], six["robots"]), ("Alpha", "Beta",
                                                                                "2"))
        self.assertEqual((six["score"], six["play_mode"]), ("0 : 0", "PlayOn"))
        self.assertEqual((float(six["ball_x_m"]), float(six["ball_y_m"])), (3.0, 2.0))
        self.assertEqual((rows["9.000"]["score"], rows["9.000"]["play_mode"]),
                         ("1 : 0", "Goal_Left"))
        self.assertEqual(rows["11.000"]["play_mode"], "KickOff_Right")

    def test_the_live_stream_draws_the_same_game(self):
        self.assertEqual(self.live_code, 0, self.live_err)
        live = rows_of(os.path.join(self.dir, "live"))
        self.assertEqual(len(live), 56)
        for t, score, mode in (("6.000", "0 : 0", "PlayOn"), ("9.000", "1 : 0", "Goal_Left"),
                               ("11.000", "1 : 0", "KickOff_Right")):
            self.assertEqual((live[t]["score"], live[t]["play_mode"]), (score, mode), t)
        self.assertEqual((float(live["6.000"]["ball_x_m"]), float(live["6.000"]["ball_y_m"])),
                         (3.0, 2.0))
        # The trainer's second ball move (to x 14.2, rolling into the goal) reaches a
        # monitor connection as an update too: the ball is behind the goal line.
        self.assertGreater(float(live["8.000"]["ball_x_m"]), 15.0)


if __name__ == "__main__":
    BUILD = sys.argv.pop(1)
    unittest.main(verbosity=2)
