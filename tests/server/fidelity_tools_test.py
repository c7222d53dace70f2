#!/usr/bin/python3
"""rc3d.fidelity (PYTHONPATH=python): path on made-up logs, beam_shim over real sockets."""
import io
import json
import os
import socket
import subprocess
import sys
import tempfile
import threading
import unittest
from contextlib import redirect_stdout

from rc3d.fidelity import beam_shim, path
from rc3d.paths import module_command, python_env
from rc3d.wire import recv_frame, send_frame


def message(k, x, y, z, orien_deg, head_yaw_deg=0.0):
    return (f"(time (now {k * 0.02:.2f}))(HJ (n hj1) (ax {head_yaw_deg:.2f}))"
            f"(See (mypos {x:.3f} {y:.3f} {z:.3f}) (myorien {orien_deg:.2f}))")


class Path(unittest.TestCase):
    def setUp(self):
        scratch = tempfile.TemporaryDirectory(prefix="rc3d-fidelity-test-")
        self.addCleanup(scratch.cleanup)
        self.dir, self.logs = scratch.name, 0

    def write_log(self, lines):
        self.logs += 1
        name = os.path.join(self.dir, f"log{self.logs}.txt")
        with open(name, "w") as f:
            f.write("\n".join(lines) + "\n")
        return name

    def test_torso_heading_is_the_head_heading_less_the_head_yaw(self):
        log = self.write_log([message(1, 0, 0, 0.5, 30.0, head_yaw_deg=40.0)])
        (k, x, y, z, heading), = path.read_path(log)
        self.assertEqual(k, 1)
        self.assertAlmostEqual(heading, -10.0)

    def test_distance_by_direction_in_the_robot_frame(self):
        # Facing +y (heading 90): 1 m along +y is forward, then 0.5 m along +x is right.
        lines = [message(k, 0, 0.01 * k, 0.5, 90.0) for k in range(0, 101)]
        lines += [message(100 + k, 0.01 * k, 1.0, 0.5, 90.0) for k in range(1, 51)]
        m = path.motion_summary(path.read_path(self.write_log(lines)), walk_from=1, stride=1)
        self.assertAlmostEqual(m["forward_m"], 1.0, places=6)
        self.assertAlmostEqual(m["right_m"], 0.5, places=6)
        self.assertAlmostEqual(m["left_m"] + m["backward_m"], 0.0, places=6)
        self.assertAlmostEqual(m["walked_m"], 1.5, places=6)
        self.assertEqual(m["falls"], 0)

    def test_the_stride_ignores_sway_and_counts_falls(self):
        # Walks 1 m along x with a 2 cm side sway every other sample, then falls.
        lines = [message(k, 0.01 * k, 0.02 * (k % 2), 0.5, 0.0) for k in range(0, 101)]
        lines += [message(101, 1.0, 0.0, 0.1, 0.0), message(102, 1.0, 0.0, 0.1, 0.0)]
        samples = path.read_path(self.write_log(lines))
        coarse = path.motion_summary(samples, walk_from=1, stride=10)
        fine = path.motion_summary(samples, walk_from=1, stride=1)
        self.assertLess(coarse["walked_m"], 1.05)
        self.assertGreater(fine["walked_m"], 2.0)
        self.assertEqual(coarse["falls"], 1)
        self.assertFalse(path.end_state(samples)["upright"])

    def test_two_logs_end_points_as_a_share_of_the_distance(self):
        rec = self.write_log([message(k, 0.02 * k, 0, 0.5, 0.0) for k in range(0, 101)])
        got = self.write_log([message(k, 0.02 * k, 0, 0.5, 0.0) for k in range(0, 100)] +
                        [message(100, 2.1, 0.0, 0.1, 0.0)])
        out = os.path.join(self.dir, "r.json")
        sys.argv = ["path.py", rec, got, "--json", out]
        with redirect_stdout(io.StringIO()) as printed:
            path.main()
        self.assertIn("different upright/fallen state", printed.getvalue())
        with open(out) as f:
            r = json.load(f)
        self.assertAlmostEqual(r["end_apart_m"], 0.1, places=6)
        self.assertAlmostEqual(r["end_apart_share_of_walked"], 0.05, places=6)
        self.assertFalse(r["same_upright"])

    def test_a_log_without_ground_truth_is_a_clear_error(self):
        with self.assertRaises(SystemExit) as e:
            path.read_path(self.write_log(["(time (now 0.02))(GYR (n torso) (rt 0 0 0))"]))
        self.assertIn("no (mypos", str(e.exception))
        with self.assertRaises(SystemExit) as e:
            path.read_path("/nonexistent/log.txt")
        self.assertIn("cannot read", str(e.exception))


def listener():
    s = socket.socket()
    s.bind(("127.0.0.1", 0))
    s.listen(1)
    return s, s.getsockname()[1]


class BeamShim(unittest.TestCase):
    """A fake server and trainer port, the shim between them and a fake agent."""

    def test_ball_placed_relative_to_the_robot_logged_and_stopped(self):
        server_lis, server_port = listener()
        trainer_lis, trainer_port = listener()
        scratch = tempfile.TemporaryDirectory(prefix="rc3d-fidelity-test-")
        self.addCleanup(scratch.cleanup)
        log = os.path.join(scratch.name, "log.txt")
        trainer_got, server_got = [], []

        def trainer():
            c, _ = trainer_lis.accept()
            c.sendall(b"\x00" * 100000)  # monitor output the shim must read and drop
            try:
                while True:
                    trainer_got.append(recv_frame(c).decode())
            except (EOFError, OSError):
                pass

        def server():
            c, _ = server_lis.accept()
            server_got.append(recv_frame(c).decode())  # the scene
            try:
                for k in range(1, 6):
                    send_frame(c, message(k, -3.0 + 0.1 * k, 1.0, 0.5, 0.0))
                    server_got.append(recv_frame(c).decode())
            except (EOFError, OSError):
                pass

        threads = [threading.Thread(target=f, daemon=True) for f in (trainer, server)]
        for t in threads:
            t.start()
        # --listen 0: the kernel picks the shim's port, which it prints once it listens.
        shim = subprocess.Popen(module_command("rc3d.fidelity.beam_shim", "--listen", 0,
                                               "--server-port", server_port,
                                               "--trainer-port", trainer_port, "--ball",
                                               "2:0.5:-1", "--kickoff-after", 3, "--log", log,
                                               "--count", 4),
                                stdout=subprocess.PIPE, stderr=subprocess.PIPE, text=True,
                                env=python_env())
        said = shim.stdout.readline()
        self.assertTrue(said.startswith("beam_shim.py: listening on port "), said)
        agent = socket.create_connection(("127.0.0.1", int(said.split()[-1])))
        send_frame(agent, "(scene rsg/agent/nao/nao_hetero.rsg 0)")
        got = []
        try:
            while True:
                got.append(recv_frame(agent).decode())
                send_frame(agent, "(beam -3 1 0)(syn)" if len(got) == 1 else "(syn)")
        except (EOFError, OSError):
            pass
        _, err = shim.communicate(timeout=30)
        for t in threads:
            t.join(timeout=5)
        for s in (agent, server_lis, trainer_lis):
            s.close()
        self.assertEqual(len(got), 4, err)
        self.assertIn("4 messages relayed", err)
        self.assertEqual(server_got[0], "(scene rsg/agent/nao/nao_hetero.rsg 0)")
        # Repeated beams until the kick-off (message 3), then none.
        self.assertEqual(server_got[1:5], ["(beam -3 1 0)(syn)", "(beam -3 1 0)(syn)",
                                           "(syn)", "(syn)"])
        # The robot was at (-2.8, 1.0) after message 2: the ball goes 0.5 m ahead, 1 m right.
        self.assertEqual(trainer_got, ["(ball (pos -2.300 0.000 0.042) (vel 0 0 0))",
                                       "(kickOff Left)"])
        with open(log) as f:
            self.assertEqual(f.read().splitlines(), got)

    def test_ball_option_with_and_without_a_velocity(self):
        self.assertEqual(beam_shim.ball_move("2:0.5:-1"), (2, 0.5, -1.0, 0.0, 0.0))
        self.assertEqual(beam_shim.ball_move("290:0.8:1.0:0:-1.5"), (290, 0.8, 1.0, 0.0, -1.5))
        with self.assertRaises(ValueError):
            beam_shim.ball_move("3:1:1:2")  # a velocity needs both components

    def test_a_bad_ball_option_is_a_usage_error(self):
        r = subprocess.run(module_command("rc3d.fidelity.beam_shim", "--listen", 1,
                                          "--server-port", 2, "--trainer-port", 3, "--ball",
                                          "3:x:1"),
                           capture_output=True, text=True, timeout=30, env=python_env())
        self.assertEqual(r.returncode, 2)
        self.assertIn("--ball", r.stderr)


if __name__ == "__main__":
    unittest.main()
