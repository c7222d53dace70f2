#!/usr/bin/python3
"""Tests of ./run experiment kick over a server's sockets (rc3d.kick_episode; PYTHONPATH=python).

    kick_test.py unit           the pure pieces: the ball's placement from the torso
                                pose, the scene-graph ball watch, the figures
    kick_test.py BUILD sockets  one long kick through simserver-lite's sockets, the
                                ball put by the trainer's (ball ..) and followed in
                                the scene graph as on the stock server: it goes far
                                and forward and the robot stays up
"""

import math
import os
import sys
import tempfile
import types
import unittest

from rc3d import kick_episode as ke

BUILD = None


class Placement(unittest.TestCase):
    def test_the_ball_goes_ahead_and_left_in_the_robot_frame(self):
        cmd, (x, y) = ke.placed_ball_command((1.0, 2.0, math.pi / 2), (0.2, -0.05))
        # Facing +y: forward is +y, left is -x.
        self.assertAlmostEqual(x, 1.05, places=9)
        self.assertAlmostEqual(y, 2.2, places=9)
        self.assertEqual(cmd, "(ball (pos 1.0500 2.2000 0.042) (vel 0 0 0))")


def scene(ball, torso_z, t):
    view = types.SimpleNamespace(ball=lambda: ball)
    return types.SimpleNamespace(view=view, torso=lambda: (0.0, 0.0, torso_z, 0.0),
                                 game_time_s=t)


class Watch(unittest.TestCase):
    def test_contact_end_and_lowest_torso(self):
        w = ke.BallWatch((-7.8, 0.0), 0.1)
        w.sample(scene((0.0, 0.0, 0.04), 0.05, 0.02))  # before the placement: not counted
        w.sample(scene((-7.8, 0.0, 0.04), 0.33, 1.00))
        w.sample(scene((-7.79, 0.0, 0.04), 0.31, 2.00))  # 1 cm: not yet contact
        w.sample(scene((-7.77, 0.0, 0.04), 0.30, 2.04))  # 3 cm: contact
        w.sample(scene((-7.0, 0.0, 0.04), 0.10, 2.04))   # the same time stamp: ignored
        w.sample(scene((-5.8, 0.1, 0.04), 0.32, 9.00))
        e = w.episode()
        self.assertEqual(e["ball"]["moved_s"], 2.04)
        self.assertEqual(e["ball"]["final_m"], [-5.8, 0.1])
        self.assertAlmostEqual(e["min_torso_z_m"], 0.30)
        f = ke.figures(e)
        self.assertAlmostEqual(f["distance_m"], math.hypot(2.0, 0.1))
        self.assertAlmostEqual(f["contact_s"], 2.04 - ke.KICK_AT_S)
        self.assertFalse(f["fell"])
        self.assertAlmostEqual(f["direction_deg"], math.degrees(math.atan2(0.1, 2.0) - 0.1))

    def test_a_ball_never_seen_is_no_kick(self):
        f = ke.figures(ke.BallWatch((-7.8, 0.0), 0.0).episode())
        self.assertTrue(f["fell"])  # no torso seen: counted as down
        self.assertEqual(f["distance_m"], 0.0)
        self.assertIsNone(f["contact_s"])


class Sockets(unittest.TestCase):
    def test_a_long_kick_over_simserver_lite_sockets(self):
        from rc3d.runner.processes import start_server
        with tempfile.TemporaryDirectory(prefix="rc3d-kick-sockets-") as d:
            proc, port, mport, _ = start_server(BUILD, d, seed=1, ground_truth_log=False)
            try:
                k = ke.run_kick_on_server(BUILD, f"127.0.0.1:{port}", mport, 1, "right",
                                          scratch=d)
                inproc = ke.run_kick(BUILD, 1, "right", scratch=d)
            finally:
                proc.terminate()
                proc.wait(timeout=10)
        self.assertIsNotNone(k["contact_s"], k)
        self.assertFalse(k["fell"], k)
        self.assertGreater(k["forward_m"], 2.0, k)
        self.assertLess(abs(k["lateral_m"]), 0.35 * k["forward_m"], k)
        # The same kick in process: the ball goes about as far.
        self.assertLess(abs(k["distance_m"] - inproc["distance_m"]), 0.3 * inproc["distance_m"],
                        (k, inproc))


if __name__ == "__main__":
    mode = sys.argv[-1]
    if mode == "sockets":
        BUILD = os.path.abspath(sys.argv[1])
        suite = unittest.TestLoader().loadTestsFromTestCase(Sockets)
    else:
        suite = unittest.TestSuite(unittest.TestLoader().loadTestsFromTestCase(c)
                                   for c in (Placement, Watch))
    sys.exit(0 if unittest.TextTestRunner(verbosity=2).run(suite).wasSuccessful() else 1)
