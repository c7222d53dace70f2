"""./run render on the game logs of tests/data/game-logs (one from the stock server,
one from simserver-lite --record, the same scripted session): the frames it draws say
what the logs hold (score and play mode texts, the ball's pixel for a known ball
position, a frame count per time range), and bad input gets a clear error.

Run by ctest (label unit) with python/ on PYTHONPATH."""

import bz2
import csv
import os
import socket
import subprocess
import sys
import tempfile
import unittest

import matplotlib.image
import numpy as np

from rc3d.render import draw
from rc3d.render.sources import Snapshot
from rc3d.runner.scene import MonitorView, RobotPose

HERE = os.path.dirname(os.path.abspath(__file__))
LOGS = os.path.join(HERE, "..", "data", "game-logs")
LITE = os.path.join(LOGS, "simserver-lite.log.bz2")
STOCK = os.path.join(LOGS, "rcssserver3d-0.7.3.log.bz2")


# Every file the tests write goes here; removed when the tests end.
SCRATCH = tempfile.TemporaryDirectory(prefix="render-test-")


def render(*args):
    """Runs the command; (exit code, stderr, frames.csv rows or [])."""
    out = tempfile.mkdtemp(dir=SCRATCH.name)
    proc = subprocess.run([sys.executable, "-m", "rc3d.render", *args, "--out", out],
                          capture_output=True, text=True, timeout=120)
    rows = []
    path = os.path.join(out, "frames.csv")
    if os.path.exists(path):
        with open(path) as f:
            rows = list(csv.DictReader(f))
    return proc.returncode, proc.stderr, rows, out


def row_at(rows, t):
    return next(r for r in rows if abs(float(r["game_time_s"]) - t) < 1e-6)


def colour_centroid(png, rgb, tolerance=40):
    """(column, row) centre of the pixels of one colour, and how many there are."""
    img = matplotlib.image.imread(png)[:, :, :3] * 255.0
    mask = np.all(np.abs(img - np.array(rgb)) < tolerance, axis=2)
    rows, cols = np.nonzero(mask)
    if len(rows) == 0:
        return None, 0
    return (cols.mean() + 0.5, rows.mean() + 0.5), len(rows)


class KeptLogs(unittest.TestCase):
    def test_the_logs_are_there(self):
        for log in (LITE, STOCK):
            self.assertTrue(os.path.getsize(log) > 10000, f"missing fixture {log}")

    def check_session(self, log, before_goal_s, after_goal_s):
        code, err, rows, out = render(log, "--png", "--from", "5", "--to", "9")
        self.assertEqual(code, 0, err)
        # 5 fps (the default) over 5..9 s: 21 frames, one PNG each.
        self.assertEqual(len(rows), 21)
        self.assertEqual(sorted(f for f in os.listdir(out) if f.endswith(".png")),
                         [f"frame_{k:05d}.png" for k in range(21)])
        # The trainer put the ball at (3, 2) at 4 s: at 6 s it rests there, 0:0, PlayOn.
        six = row_at(rows, 6.0)
        self.assertEqual((six["team_left"], six["team_right"]), ("UTLeft", "UTRight"))
        self.assertEqual((six["score"], six["play_mode"], six["half"]), ("0 : 0", "PlayOn",
                                                                         "1st half"))
        self.assertEqual(six["robots"], "2")
        self.assertEqual(draw.field_to_pixel(3.0, 2.0), (780.0, 440.0))
        centre, n = colour_centroid(os.path.join(out, six["file"]), draw.BALL_RGB)
        self.assertGreater(n, 50, "the ball is drawn")
        self.assertAlmostEqual(centre[0], 780.0, delta=1.5)
        self.assertAlmostEqual(centre[1], 440.0, delta=1.5)
        # It was rolled into the right goal at 7 s: Goal_Left, 1:0.
        self.assertEqual(row_at(rows, before_goal_s)["score"], "0 : 0")
        goal = row_at(rows, after_goal_s)
        self.assertEqual((goal["score"], goal["play_mode"]), ("1 : 0", "Goal_Left"))
        self.assertGreater(float(goal["ball_x_m"]), 15.0)
        # Both robots are drawn in their team colours.
        for team in ("left", "right"):
            _, n = colour_centroid(os.path.join(out, goal["file"]), draw.TEAM_RGB[team], 25)
            self.assertGreater(n, 100, f"{team} robot drawn")
        return rows

    def test_simserver_lite_record_log(self):
        self.check_session(LITE, 7.4, 7.8)  # the goal shows at 7.58 s

    def test_stock_server_log(self):
        # The stock logger shares its change memory with the monitor connections: with
        # the trainer connected, it missed (play_mode 1) and (play_mode 3); its next
        # full state (2.8 s) says PlayOn. What the log holds is what is drawn.
        self.check_session(STOCK, 7.4, 7.6)  # the goal shows at 7.59999 s
        _, _, rows, _ = render(STOCK, "--png", "--from", "1", "--to", "3", "--fps", "1")
        self.assertEqual([r["play_mode"] for r in rows], ["BeforeKickOff", "BeforeKickOff",
                                                          "PlayOn"])
        self.assertEqual([r["clock"] for r in rows], ["00:01.00", "00:02.00", "00:03.00"])

    def test_frames_per_time_range(self):
        code, err, rows, _ = render(LITE, "--png", "--fps", "2", "--from", "0", "--to", "12")
        self.assertEqual(code, 0, err)
        # 0, 0.5, ... 11.5: the log ends at 11.98 s, before the range does.
        self.assertEqual(len(rows), 24)
        self.assertEqual([float(r["game_time_s"]) for r in rows[:3]], [0.0, 0.5, 1.0])
        # The clock shows the state drawn: the last log line (every 0.2 s) at or before.
        self.assertEqual(row_at(rows, 1.0)["clock"], "00:00.98")
        self.assertEqual(row_at(rows, 11.5)["play_mode"], "KickOff_Right")
        # Without --to, up to the log's last line (line 83, game time 11.98 s).
        _, _, rows, _ = render(LITE, "--png", "--fps", "1", "--from", "10")
        self.assertEqual([r["game_time_s"] for r in rows], ["10.000", "11.000"])
        self.assertEqual(rows[-1]["source"], "line 78")

    def test_video(self):
        code, err, rows, out = render(LITE, "--video", "--from", "5", "--to", "7")
        self.assertEqual(code, 0, err)
        self.assertEqual(len(rows), 11)
        probe = subprocess.run(
            ["ffprobe", "-v", "error", "-count_frames", "-select_streams", "v:0",
             "-show_entries", "stream=nb_read_frames,width,height,codec_name", "-of", "csv=p=0",
             os.path.join(out, "game.mp4")], capture_output=True, text=True)
        self.assertEqual(probe.returncode, 0, probe.stderr)
        self.assertEqual(probe.stdout.strip(), "h264,1320,960,11")


class BadInput(unittest.TestCase):
    def lines(self, n):
        with bz2.open(LITE, "rt") as f:
            return [next(f) for _ in range(n)]

    def write(self, text):
        f = tempfile.NamedTemporaryFile("w", suffix=".log", dir=SCRATCH.name, delete=False)
        f.write(text)
        f.close()
        return f.name

    def test_not_a_monitor_log(self):
        code, err, rows, _ = render(os.path.join(LOGS, "README.md"))
        self.assertEqual(code, 2)
        self.assertIn("is not a monitor log: line 1", err)
        self.assertEqual(rows, [])
        code, err, _, _ = render(self.write(""))
        self.assertEqual(code, 2)
        self.assertIn("is empty", err)

    def test_truncated_log_is_drawn_up_to_where_it_stops(self):
        lines = self.lines(47)  # line 47 is a full state (4.78 s), cut in its middle
        log = self.write("".join(lines[:46]) + lines[46][:len(lines[46]) // 2])
        code, err, rows, _ = render(log, "--png", "--from", "3.98", "--to", "6")
        self.assertEqual(code, 0, err)
        self.assertIn("cut off in its last line 47 (no line end)", err)
        self.assertEqual(len(rows), 4)  # 3.98 ... 4.58, where the log stops
        self.assertEqual(rows[-1]["source"], "line 46")
        self.assertEqual(rows[-1]["clock"], "00:04.58")  # line 46's game time

    def test_log_that_starts_mid_stream(self):
        # From line 34 (an update at 2.18 s); the first full state is line 47 (4.78 s).
        log = self.write("".join(self.lines(57)[33:]))
        code, err, rows, _ = render(log, "--png", "--fps", "5")
        self.assertEqual(code, 0, err)
        self.assertIn("13 update(s) before the first full state skipped", err)
        self.assertEqual(rows[0]["clock"], "00:04.78")
        self.assertEqual((rows[0]["team_left"], rows[0]["score"]), ("UTLeft", "0 : 0"))

    def test_unreachable_port(self):
        s = socket.socket()
        s.bind(("127.0.0.1", 0))
        port = s.getsockname()[1]
        s.close()
        code, err, _, _ = render(f"127.0.0.1:{port}")
        self.assertEqual(code, 2)
        self.assertIn(f"cannot connect to the monitor port 127.0.0.1:{port}", err)
        code, err, _, _ = render("no-such-file.log")
        self.assertEqual(code, 2)
        self.assertIn("no such game log, and not HOST:PORT", err)

    def test_bad_range(self):
        code, err, _, _ = render(LITE, "--from", "5", "--to", "2")
        self.assertEqual(code, 2)
        self.assertIn("--to 2 is before --from 5", err)


class Reader(unittest.TestCase):
    def test_a_robot_before_its_init_is_not_drawn(self):
        # The full state of line 17 (both robots in their teams), with the right robot
        # as the server shows one between its scene and its init: the meshes' own
        # placeholders matTeam and matNum instead of matRight and matNum1.
        with bz2.open(LITE, "rt") as f:
            line = [next(f) for _ in range(17)][-1]
        self.assertIn("(RSG 0 1)", line)
        view = MonitorView()
        view.feed(line)
        self.assertEqual([(r.team, r.unum) for r in view.robots()], [("left", 1), ("right", 1)])
        view.feed(line.replace("matNum1 matRight", "matNum matTeam").replace("matRight",
                                                                             "matTeam"))
        self.assertEqual([(r.team, r.unum) for r in view.robots()], [("left", 1)])


class Drawing(unittest.TestCase):
    def test_heading_and_the_mark_of_a_fallen_robot(self):
        up = RobotPose("left", 7, 0, -5.0, 0.0, 0.35, 0.0, 2.0)  # faces +x
        down = RobotPose("right", 9, 0, 5.0, 0.0, 0.10, 1.5708, 80.0)  # lying, faces +y
        snap = Snapshot(12.5, 2, "A", "B", 3, 1, "PlayOn", None, (up, down), "test")
        pixels, says = draw.FieldPainter().frame(snap)
        self.assertEqual((says["score"], says["clock"], says["half"]), ("3 : 1", "00:12.50",
                                                                        "2nd half"))
        self.assertEqual((says["robots"], says["fallen"]), (2, 1))
        img = pixels[:, :, :3].astype(int)

        def at(x, y):
            col, row = draw.field_to_pixel(x, y)
            return img[int(row), int(col)]

        # The heading line leaves the disc on the side the robot faces only.
        self.assertTrue(all(at(-5.0 + 0.45, 0.0) > 200), "white heading line ahead")
        self.assertFalse(all(at(-5.0 - 0.45, 0.0) > 200), "nothing behind")
        self.assertTrue(all(at(5.0, 0.45) > 200), "the lying robot's heading (+y)")
        # The cross over the fallen robot reaches past its disc; none on the standing one.
        r = draw.ROBOT_DRAWN_RADIUS_M * 1.1
        self.assertTrue(all(at(5.0 + r, 0.0 + r) < 60), "black cross over the fallen robot")
        self.assertFalse(all(at(-5.0 + r, 0.0 + r) < 60))


if __name__ == "__main__":
    try:
        unittest.main(verbosity=2)
    finally:
        SCRATCH.cleanup()
