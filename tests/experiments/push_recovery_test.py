#!/usr/bin/python3
"""Tests of ./run experiment push-recovery (rc3d.experiments.push_*; PYTHONPATH=python).

    push_recovery_test.py unit           the pure pieces: bisection, its
                                         monotonicity check, table and CSV
    push_recovery_test.py BUILD episode  in process: a large push fells the
                                         standing robot, a small one does not
    push_recovery_test.py BUILD sockets  the same through simserver-lite's
                                         sockets: rc3dPush and a thrown ball
"""

import math
import os
import re
import subprocess
import sys
import tempfile
import types
import unittest

from rc3d.experiments import push_episodes as pe
from rc3d.experiments import push_tables as pt
from rc3d.runner import pushes as push_rule
from rc3d.runner.csvio import read_csv
from rc3d.runner.monitor import Monitor
from rc3d.runner.sockets import run_scenario
from rc3d.seeds import parse_seeds, seeds_text

BUILD = None


def threshold(at):
    calls = []

    def falls(j):
        calls.append(j)
        return j >= at
    return falls, calls


class Bisection(unittest.TestCase):
    def test_finds_a_threshold_within_the_tolerance(self):
        falls, calls = threshold(2.7)
        r = pe.bisect_threshold(falls, 8.0, 0.25)
        self.assertLess(r["survived_ns"], 2.7)
        self.assertGreaterEqual(r["fell_ns"], 2.7)
        self.assertLessEqual(r["fell_ns"] - r["survived_ns"], 0.25 + 1e-9)
        self.assertEqual(r["lowest_fell_ns"], r["fell_ns"])
        self.assertTrue(r["monotone"])
        self.assertEqual(len(calls), len(set(calls)), "an impulse was run twice")
        self.assertEqual(len(calls), 2 + 5)  # 0, 8, then 8 -> 0.25 in five halvings

    def test_the_check_finds_a_fall_below_a_survived_push(self):
        # Falls from 3 N*s up, and also in a window 0.8-1.2 the bisection steps over
        # (it tries 0, 8, 4, 2, 3, 2.5, 2.75); the checks at 2.75 k/6 land in it.
        window = lambda j: j >= 3.0 or 0.8 <= j <= 1.2  # noqa: E731
        self.assertTrue(pe.bisect_threshold(window, 8.0, 0.25)["monotone"])  # unseen
        r = pe.bisect_threshold(window, 8.0, 0.25, check=5)
        self.assertEqual((r["survived_ns"], r["fell_ns"]), (2.75, 3.0))
        self.assertFalse(r["monotone"])
        self.assertTrue(0.8 <= r["lowest_fell_ns"] <= 1.2, r["lowest_fell_ns"])

    def test_the_check_runs_below_the_answer_only(self):
        falls, calls = threshold(2.7)
        r = pe.bisect_threshold(falls, 8.0, 0.25, check=3)
        self.assertEqual(len(calls), 2 + 5 + 3)
        self.assertTrue(all(j <= r["survived_ns"] for j in calls[7:]))
        self.assertTrue(r["monotone"])

    def test_falling_unpushed_and_surviving_everything(self):
        r = pe.bisect_threshold(lambda j: True, 8.0, 0.25, check=3)
        self.assertIsNone(r["survived_ns"])
        self.assertEqual(r["lowest_fell_ns"], 0.0)
        self.assertEqual(len(r["tried"]), 1)
        r = pe.bisect_threshold(lambda j: False, 8.0, 0.25)
        self.assertEqual(r["survived_ns"], 8.0)
        self.assertIsNone(r["fell_ns"])
        self.assertIsNone(r["lowest_fell_ns"])


def row(direction, mode, balance, seed, survived, fell=None, lowest=None, monotone=True):
    return {"direction": direction, "mode": mode, "balance": balance, "seed": seed,
            "push_t_s": 2.0, "survived_ns": survived,
            "fell_ns": fell if fell is not None else (None if survived is None else survived + 0.25),
            "lowest_fell_ns": lowest if lowest is not None else (
                None if survived is None else survived + 0.25),
            "monotone": monotone, "tried": {0.0: False}}


class Tables(unittest.TestCase):
    def rows(self):
        return [row("front", "stand", "on", 1, 3.0), row("front", "stand", "on", 2, 3.5),
                row("front", "stand", "on", 3, 2.5, lowest=1.0, monotone=False),
                row("front", "stand", "off", 1, 2.0), row("front", "stand", "off", 2, 3.5),
                row("front", "stand", "off", 3, 2.0)]

    def args(self):
        return types.SimpleNamespace(directions=["front"], modes=["stand"], balance=["on", "off"],
                                     tolerance=0.25, max_impulse=8.0, check=3,
                                     seeds_text="1-3")

    def test_summary_per_condition(self):
        t = {(x["balance"]): x for x in pt.summarise(self.rows())}
        self.assertEqual(t["on"]["median_ns"], 3.0)
        self.assertEqual((t["on"]["min_ns"], t["on"]["max_ns"]), (2.5, 3.5))
        self.assertEqual(t["on"]["non_monotone_seeds"], [3])
        self.assertEqual(t["on"]["lowest_fell_median_ns"], 3.25)
        self.assertEqual(t["off"]["median_ns"], 2.0)
        self.assertFalse(t["off"]["capped"])

    def test_paired_by_seed(self):
        p = pt.paired(self.rows(), "front", "stand")
        self.assertEqual((p["more"], p["less"], p["equal"]), (2, 0, 1))
        self.assertEqual(p["median_diff_ns"], 0.5)
        self.assertIsNone(pt.paired(self.rows(), "back", "stand"))

    def test_markdown_row_and_notes(self):
        rows = self.rows()
        md = pt.markdown(pt.summarise(rows), rows, self.args())
        line = [x for x in md.splitlines() if x.startswith("| front")][0]
        self.assertIn("| 3.00 (2.50-3.50) | 3.25 | 2.00 (2.00-3.50) | 2.25 | +0.50 | 2 / 0 / 1 |",
                      line)
        self.assertIn("a fall below a survived push on seed(s) 3", md)
        self.assertIn("to 0.25 N·s (--tolerance 0.25)", md)
        self.assertEqual(pe.bisection_step(8.0, 0.05), 0.03125)

    def test_csv_and_plot_are_written(self):
        rows = self.rows() + [row("front", "stand", "off", 4, None)]
        with tempfile.TemporaryDirectory() as d:
            pt.write_csv(os.path.join(d, "r.csv"), rows)
            lines = open(os.path.join(d, "r.csv")).read().splitlines()
            self.assertEqual(len(lines), 1 + len(rows))
            self.assertEqual(lines[-1], "front,stand,off,4,2.0,,,,1,1")
            pt.plot(os.path.join(d, "p.png"), pt.summarise(rows), self.args())
            self.assertGreater(os.path.getsize(os.path.join(d, "p.png")), 1000)


class Outputs(unittest.TestCase):
    def test_written_then_replotted_from_the_json_alone(self):
        rows = Tables.rows(self) + [dict(row("front", "walk", b, s, 2.0 + 0.1 * s), push_t_s=
                                         pe.push_time_s("walk", s))
                                    for b in ("on", "off") for s in (1, 2, 3)]
        args = Tables.args(self)
        args.modes = ["stand", "walk"]
        args.seeds = [1, 2, 3]
        with tempfile.TemporaryDirectory() as d:
            md, files = pt.write_outputs(d, rows, args)
            self.assertIn("push_recovery_phase.png", files)
            for name in ("table.md", "results.csv", "results.json", "push_recovery.png",
                         "push_recovery_phase.png"):
                self.assertTrue(os.path.exists(os.path.join(d, name)), name)
            os.remove(os.path.join(d, "push_recovery.png"))
            md2, _ = pt.replot(d)
            self.assertEqual(md2, md)
            self.assertTrue(os.path.exists(os.path.join(d, "push_recovery.png")))

    def test_peak_tilt_and_the_tilt_table(self):
        truth = [{"t_s": 0.02 * k, "roll_rad": 0.0, "pitch_rad": 0.3 if k == 150 else 0.01}
                 for k in range(300)]
        self.assertEqual(pe.peak_tilt_rad(truth, 2.0), 0.3)  # t = 3.0 s is in [2, 3.5]
        self.assertEqual(pe.peak_tilt_rad(truth, 3.1), 0.01)
        self.assertIsNone(pe.peak_tilt_rad(truth, 10.0))
        rows = Tables.rows(self)
        for r, tilt in zip(rows, (0.2, 0.3, None, 0.1, 0.1, 0.12)):
            r["peak_tilt_rad"] = {"2.0": tilt, "4.0": None}  # as results.json holds it
        t = {x["balance"]: x for x in pt.summarise(rows)}
        self.assertEqual((t["on"]["tilt_median_rad"], t["on"]["tilt_seeds"]), (0.25, 2))
        self.assertEqual((t["off"]["tilt_median_rad"], t["off"]["tilt_seeds"]), (0.1, 3))
        md = pt.markdown(pt.summarise(rows), rows, Tables.args(self))
        self.assertIn("| front | stand | 0.250 (2) | 0.100 (3) |", md)

    def test_replot_merges_a_second_run_of_the_same_settings(self):
        args = Tables.args(self)
        args.seeds = [1, 2, 3]
        gains = [row("front", "stand", "x2.5", s, 3.5) for s in (1, 2, 3)]
        with tempfile.TemporaryDirectory() as d:
            a, b = os.path.join(d, "a"), os.path.join(d, "b")
            os.makedirs(a)
            os.makedirs(b)
            pt.write_outputs(a, Tables.rows(self), args)
            args.balance = ["x2.5"]
            pt.write_outputs(b, gains, args)
            md, _ = pt.replot(a, [b])
            self.assertIn("| direction | mode | x2.5 |", md)
            self.assertIn("vs OFF +1.50 (2/0/1)", md)  # OFF 2.0, 3.5, 2.0
            args.tolerance = 0.1
            pt.write_outputs(b, gains, args)
            with self.assertRaises(pe.ExperimentError):
                pt.replot(a, [b])

    def test_seeds_text(self):
        self.assertEqual(seeds_text([3, 1, 2, 5, 7, 8]), "1-3,5,7-8")
        self.assertEqual(seeds_text(parse_seeds("1-10")), "1-10")


class Pieces(unittest.TestCase):
    def test_push_time_samples_the_gait_cycle(self):
        self.assertEqual(pe.push_time_s("stand", 4), pe.PUSH_AT_S["stand"])
        times = [pe.push_time_s("walk", s) for s in range(1, pe.PHASES_PER_CYCLE + 2)]
        steps = [b - a for a, b in zip(times, times[1:pe.PHASES_PER_CYCLE])]
        for d in steps:
            self.assertAlmostEqual(d, pe.GAIT_CYCLE_S / pe.PHASES_PER_CYCLE, places=3)
        self.assertEqual(times[0], times[pe.PHASES_PER_CYCLE])  # the next cycle repeats

    def test_balance_off_zeroes_every_gain_of_every_set(self):
        import yaml
        with tempfile.TemporaryDirectory() as d:
            folder = pe.write_walk_sets(os.path.join(d, "walk-off"), False)
            names = sorted(os.listdir(folder))
            self.assertIn("base.yaml", names)
            self.assertGreaterEqual(len(names), 5)
            for n in names:
                bal = yaml.safe_load(open(os.path.join(folder, n)))["balance"]
                for k in pe.BALANCE_KEYS:
                    self.assertEqual(bal[k], 0.0, f"{n} {k}")
            folder = pe.write_walk_sets(os.path.join(d, "walk-on"), True)
            on = yaml.safe_load(open(os.path.join(folder, "forward.yaml")))["balance"]
            self.assertGreater(on["kp_pitch"], 0.0)

    def test_scaled_gains_and_their_labels(self):
        import yaml
        self.assertEqual([pe.balance_scale(b) for b in ("on", "off", "x2.5")], [1.0, 0.0, 2.5])
        for bad in ("x0", "x-1", "xx", "half", ""):
            with self.assertRaises(pe.ExperimentError):
                pe.balance_scale(bad)
        with tempfile.TemporaryDirectory() as d:
            on = yaml.safe_load(open(os.path.join(pe.write_walk_sets(
                os.path.join(d, "walk-on"), 1.0), "side.yaml")))["balance"]
            x5 = yaml.safe_load(open(os.path.join(pe.write_walk_sets(
                os.path.join(d, "walk-x5"), 5.0), "side.yaml")))["balance"]
        self.assertAlmostEqual(x5["kp_pitch"], 5 * on["kp_pitch"])
        self.assertEqual(x5["kp_roll"], pe.GAIN_MAX)  # 5 x 0.507 capped at the range

    def test_scaled_gains_get_their_own_table(self):
        rows = Tables.rows(self) + [row("front", "stand", "x2", 1, 1.5)]
        args = Tables.args(self)
        args.balance = ["on", "off", "x2"]
        md = pt.markdown(pt.summarise(rows), rows, args)
        self.assertIn("| direction | mode | x2 |", md)
        # Seed 1: x2 survived 1.5, OFF 2.0.
        self.assertIn("| front | stand | 1.50 (1.50-1.50); 1.75; vs OFF -0.50 (0/1/0) |", md)

    def test_scenario_has_the_push_at_its_time(self):
        text = pe.scenario_text("walk", "left", 1.5, seed=2)
        self.assertIn("vx_mps: 0.3", text)
        self.assertIn(f"t_s: {pe.push_time_s('walk', 2):g}, action: push", text)
        self.assertIn("dir_deg: 90", text)
        self.assertNotIn("action: push", pe.scenario_text("stand", "front", 0.0))

    def test_push_commands_rc3dpush_and_ball(self):
        push = {"t_s": 1.0, "dir_rad": math.pi / 2, "impulse_ns": 2.0, "frame": "robot"}
        # Facing +y (yaw 90 deg): "left" of the robot is -x in the world.
        (cmd,) = push_rule.push_commands(push, (1.0, 2.0, 0.35, math.pi / 2), "rc3dPush")
        vals = [float(v) for v in cmd.split("(impulse ")[1].rstrip(")").split()]
        self.assertTrue(cmd.startswith("(rc3dPush (team Left) (unum 1) (impulse "))
        self.assertAlmostEqual(vals[0], -2.0, places=5)
        self.assertAlmostEqual(vals[1], 0.0, places=5)
        (ball,) = push_rule.push_commands(push, (1.0, 2.0, 0.35, math.pi / 2), "ball")
        pos = [float(v) for v in ball.split("(pos ")[1].split(")")[0].split()]
        vel = [float(v) for v in ball.split("(vel ")[1].split(")")[0].split()]
        self.assertGreater(pos[0], 1.0)  # comes from the robot's right (+x) side
        self.assertAlmostEqual(pos[2], 0.35)
        self.assertLess(vel[0], 0.0)
        self.assertAlmostEqual(abs(vel[0]) * push_rule.BALL_MASS_KG * push_rule.BALL_TRANSFER,
                               2.0, places=3)
        world = dict(push, frame="world")
        (cmd,) = push_rule.push_commands(world, (1.0, 2.0, 0.35, math.pi / 2), "rc3dPush")
        self.assertIn("(impulse 0.000000 2.000000 0)", cmd)

    def test_sender_sends_each_push_once_at_its_time_and_resets_a_thrown_ball(self):
        sent = []
        pushes = [{"t_s": 2.0, "dir_rad": 0.0, "impulse_ns": 1.0, "frame": "robot"}]
        s = push_rule.PushSender(pushes, "ball", lambda *c: sent.extend(c))
        for k in range(200):
            s.feed(k * 0.02, (0.0, 0.0, 0.35, 0.0))
        self.assertEqual(len(sent), 2)
        self.assertTrue(sent[0].startswith("(ball (pos -0.0820 0.0000 0.3500) (vel "))
        self.assertEqual(sent[1], push_rule.BALL_RESET)
        self.assertEqual(s.sent[0][0], 2.0)
        sent.clear()
        # Method left open: decided at the first push (a server without rc3dGT: ball).
        asked = []
        s = push_rule.PushSender(pushes, None, lambda *c: sent.extend(c),
                                   detect=lambda: asked.append(1) or "rc3dPush")
        for k in range(200):
            s.feed(k * 0.02, (0.0, 0.0, 0.35, 0.0))
        self.assertEqual((len(asked), s.method), (1, "rc3dPush"))
        self.assertEqual(len(sent), 1)
        self.assertTrue(sent[0].startswith("(rc3dPush "))
        sent.clear()
        s = push_rule.PushSender(pushes, "rc3dPush", lambda *c: sent.extend(c))
        for k in range(200):
            s.feed(k * 0.02, (0.0, 0.0, 0.35, 0.0))
        self.assertEqual(len(sent), 1)

    def test_a_thrown_ball_is_reset_only_after_ground_truth_shows_it_thrown(self):
        # Over sockets in sync mode the server runs ahead of the monitor reader: the
        # samples after the one that sent the throw were made before the server ran
        # it. Timed from them, the reset would reach the same trainer cycle as the
        # throw and cancel it (the robot never hit).
        sent = []
        pushes = [{"t_s": 2.0, "dir_rad": 0.0, "impulse_ns": 1.0, "frame": "robot"}]
        s = push_rule.PushSender(pushes, "ball", lambda *c: sent.extend(c))
        t = 0.0
        for _ in range(101):  # the ball on the centre spot up to and past 2.0 + 0.1 s
            s.feed(t, (-5.0, 0.0, 0.35, 0.0), (0.0, 0.0))
            t += 0.02
        self.assertEqual(len(sent), 1)
        self.assertTrue(sent[0].startswith("(ball (pos "))
        for _ in range(5):  # now the server ran the throw: the ball is at the robot
            s.feed(t, (-5.0, 0.0, 0.35, 0.0), (-5.1, 0.0))
            t += 0.02
        self.assertEqual(len(sent), 1, "reset before 0.1 s since the throw was seen")
        for _ in range(2):
            s.feed(t, (-5.0, 0.0, 0.35, 0.0), (-4.0, 0.0))
            t += 0.02
        self.assertEqual(sent[1:], [push_rule.BALL_RESET])


# ----------------------------------------------------------------- with a build


STAND_PUSH = """description: a push test
start: {{x_m: -5.0, y_m: 0.0, rot_deg: 0}}
duration_s: 5
timeline:
  - {{t_s: 0, action: stop}}
  - {{t_s: 1.5, action: push, push: {{dir_deg: {dir:g}, impulse_ns: {j:g}}}}}
"""


class Episode(unittest.TestCase):
    """In process (rc3d-episode): the push arrives and it matters how hard it is."""

    def test_a_large_push_fells_the_robot_and_a_small_one_does_not(self):
        with tempfile.TemporaryDirectory() as work:
            sets = pe.write_walk_sets(os.path.join(work, "walk-on"), True)
            small = pe.episode_falls(BUILD, work, sets, "stand", "front", 0.3, 1)
            large = pe.episode_falls(BUILD, work, sets, "stand", "front", 8.0, 1)
        self.assertFalse(small, "a 0.3 N*s push felled the standing robot")
        self.assertTrue(large, "an 8 N*s push did not fell the standing robot")


class Sockets(unittest.TestCase):
    """Through simserver-lite's sockets: the runner sends the push by rc3dPush
    (the monitor extension) and, as on any server, by a thrown ball."""

    def run_push(self, work, j, method, direction=0.0, peak_speed=False):
        name = f"push-{method}-{j:g}-{direction:g}"
        path = os.path.join(work, name + ".yaml")
        with open(path, "w") as f:
            f.write(STAND_PUSH.format(dir=direction, j=j))
        r = run_scenario(path, BUILD, work, quiet=True, plots=False,
                                     push_method=method)
        self.assertEqual(len(r["pushes_sent"]), 1, r.get("pushes_not_sent"))
        self.assertLess(abs(r["pushes_sent"][0]["t_s"] - 1.5), 0.2)
        if not peak_speed:
            return r["falls_ground_truth"] > 0
        # Peak whole-body CoM speed over the cycles around the push.
        rows = read_csv(os.path.join(work, name, "ground_truth.csv"))
        rows = [x for x in rows if 1.3 <= x["t_s"] <= 1.8]
        return max(math.hypot(b["com_x_m"] - a["com_x_m"], b["com_y_m"] - a["com_y_m"]) /
                   (b["t_s"] - a["t_s"]) for a, b in zip(rows, rows[1:]))

    def test_rc3dpush(self):
        with tempfile.TemporaryDirectory() as work:
            self.assertFalse(self.run_push(work, 0.3, "rc3dPush"))
            self.assertTrue(self.run_push(work, 8.0, "rc3dPush"))

    def test_thrown_ball(self):
        with tempfile.TemporaryDirectory() as work:
            self.assertFalse(self.run_push(work, 0.3, "ball"))
            self.assertTrue(self.run_push(work, 8.0, "ball"))

    def test_a_server_without_ground_truth_gets_a_ball_timed_by_the_scene_graph(self):
        # A long-lived simserver-lite (--server) that is never asked for rc3dGT:
        # as with the stock rcssserver3d, the runner has only the scene graph.
        orig = Monitor.send

        def send(monitor, *commands):
            commands = [c for c in commands if c != "(rc3dGroundTruth on)"]
            if commands:
                orig(monitor, *commands)

        proc = subprocess.Popen([os.path.join(BUILD, "simserver-lite", "simserver-lite"),
                                 "--agent-port", "0", "--monitor-port", "0", "--sync"],
                                stdout=subprocess.PIPE, stderr=subprocess.DEVNULL, text=True)
        try:
            ports = re.search(r"agent port (\d+) monitor port (\d+)", proc.stdout.readline())
            Monitor.send = send
            with tempfile.TemporaryDirectory() as work:
                fell = {}
                for j in (0.3, 8.0):
                    path = os.path.join(work, f"scene-{j:g}.yaml")
                    with open(path, "w") as f:
                        f.write(STAND_PUSH.format(dir=0, j=j))
                    r = run_scenario(path, BUILD, work, quiet=True, plots=False,
                                                 server=f"127.0.0.1:{ports.group(1)}",
                                                 monitor_port=int(ports.group(2)))
                    self.assertNotIn("falls_ground_truth", r)
                    (sent,) = r["pushes_sent"]
                    self.assertTrue(sent["commands"][0].startswith("(ball (pos "), sent)
                    self.assertLess(abs(sent["t_s"] - 1.5), 0.1)
                    fell[j] = r["falls_scene_graph"] > 0
                self.assertEqual(fell, {0.3: False, 8.0: True})
        finally:
            Monitor.send = orig
            proc.terminate()
            proc.wait(timeout=10)

    def test_a_thrown_ball_hands_on_about_the_impulse(self):
        # 1.5 N*s from behind and from the right (the ball hits an arm): the CoM
        # speed it gives is within 10 % of rc3dPush's (measured 94-95 %).
        with tempfile.TemporaryDirectory() as work:
            for direction in (0.0, 90.0):
                push = self.run_push(work, 1.5, "rc3dPush", direction, peak_speed=True)
                ball = self.run_push(work, 1.5, "ball", direction, peak_speed=True)
                self.assertGreater(push, 0.15, "rc3dPush did not move the CoM")
                self.assertAlmostEqual(ball / push, 1.0, delta=0.1, msg=f"dir {direction}")


def main():
    global BUILD
    argv = sys.argv[1:]
    if argv == ["unit"]:
        suites = [Bisection, Tables, Outputs, Pieces]
    elif len(argv) == 2 and argv[1] in ("episode", "sockets"):
        BUILD = argv[0]
        suites = [Episode] if argv[1] == "episode" else [Sockets]
    else:
        print(__doc__, file=sys.stderr)
        return 2
    loader = unittest.TestLoader()
    suite = unittest.TestSuite(loader.loadTestsFromTestCase(s) for s in suites)
    return 0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1


if __name__ == "__main__":
    sys.exit(main())
