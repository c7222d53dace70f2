#!/usr/bin/python3
"""Two robots at once against the stock rcssserver3d 0.7.3: rc3d.fidelity.two_agents
(two scripted agents side by side, pushing into each other and falling;
the second connects while the first is running) against the executable, compared with
the stock server's messages for the same session (tests/data/rcssserver3d-0.7.3/
two_agents_A.txt, two_agents_B.txt, README there): every message of both agents, time
stamps and the noisy See polar values aside, identical. And the noise-off session
(two_agents --facing, vision_pair_A.txt, vision_pair_B.txt): two robots 1 m apart
facing each other, recorded with the stock server's vision noise off; every message of
both, See and all (every flag, goal post, ball, body part and line, and what is in
view), identical with only the time stamp removed.

    two_agents_test.py SIMSERVER_LITE_EXECUTABLE
"""
import os
import queue
import re
import subprocess
import sys
import threading
import unittest

from rc3d.fidelity import two_agents
from rc3d.paths import repo_path

DATA = repo_path("tests", "data", "rcssserver3d-0.7.3")
EXE = None


def parts_of(message, unum):
    """The body parts of robot `unum` (team Pair) in a message's See."""
    at = message.find(f"(P (team Pair) (id {unum})")
    if at < 0:
        return set()
    end = message.find("(P ", at + 1)
    item = message[at:end if end >= 0 else len(message)]
    return set(re.findall(r"\((head|rlowerarm|llowerarm|rfoot|lfoot) \(pol", item))


class TwoAgents(unittest.TestCase):
    def setUp(self):
        self.server = subprocess.Popen(
            [EXE, "--agent-port", "0", "--monitor-port", "0", "--sync", "--noise", "off",
             "--ground-truth-in-see"], stdout=subprocess.PIPE, stderr=subprocess.PIPE,
            text=True)
        line = self.server.stdout.readline()  # "simserver-lite: agent port N monitor port M"
        words = line.split()
        self.assertIn("port", words, line)
        self.port = int(words[words.index("port") + 1])
        # The server's log, read as it comes (so it never blocks on a full pipe).
        self.log = queue.Queue()
        threading.Thread(target=lambda: [self.log.put(l) for l in self.server.stderr],
                         daemon=True).start()

    def tearDown(self):
        self.server.terminate()
        self.server.wait(timeout=30)

    def agents_accepted(self, n, timeout_s=30):
        """Returns once the server has logged n agent connections (its accept)."""
        seen = 0
        while seen < n:
            line = self.log.get(timeout=timeout_s)
            seen += line.startswith("simserver-lite: agent ") and line.rstrip().endswith(
                " connected")

    def test_both_agents_see_what_they_saw_on_the_stock_server(self):
        # A answers its 12th message only once the server has accepted B, as the stock
        # session had it; a wait on the wall clock would leave that to the scheduler.
        got_a, got_b = two_agents.run(self.port, 300, b_accepted=lambda: self.agents_accepted(2))
        for name, got in (("A", got_a), ("B", got_b)):
            with open(os.path.join(DATA, f"two_agents_{name}.txt")) as f:
                stock = f.read().splitlines()
            # B started later: both logs end when A has 300 messages, B's within a message.
            self.assertGreaterEqual(min(len(got), len(stock)), 280, name)
            for k, (ours, theirs) in enumerate(zip(got, stock), start=1):
                self.assertEqual(two_agents.comparable(ours), two_agents.comparable(theirs),
                                 f"agent {name}, message {k}")
        # The session is what it claims: the robots touched and fell (B's torso rates).
        self.assertTrue(any("(rt " in m and abs(float(m.split("(rt ")[1].split()[0])) > 50
                            for m in got_b))

    def test_facing_robots_see_each_other_as_on_the_noise_off_stock_server(self):
        got_a, got_b = two_agents.run(self.port, 240, gap=1.0, facing=True,
                                      b_accepted=lambda: self.agents_accepted(2))
        for name, other, got in (("A", 2, got_a), ("B", 1, got_b)):
            with open(os.path.join(DATA, f"vision_pair_{name}.txt")) as f:
                stock = f.read().splitlines()
            self.assertGreaterEqual(min(len(got), len(stock)), 220, name)
            sees = 0
            for k, (ours, theirs) in enumerate(zip(got, stock), start=1):
                self.assertEqual(two_agents.without_time(ours), two_agents.without_time(theirs),
                                 f"agent {name}, message {k}")
                sees += "(See " in theirs
            # What the session claims: each saw all five of the other's parts at once.
            self.assertGreater(sees, 70, name)
            whole = [m for m in stock if len(parts_of(m, other)) == 5]
            self.assertGreater(len(whole), 5, name)
            print(f"[stock] vision_pair_{name}: {len(stock)} messages, {sees} Sees "
                  f"identical, the other robot's five parts seen together in {len(whole)}",
                  file=sys.stderr)

    def test_comparable_drops_the_time_and_the_noisy_see(self):
        m = ("(time (now 1.00))(GS (t 0.00) (pm BeforeKickOff))(See (F1L (pol 1.0 2.0 3.0)) "
             "(L (pol 1 2 3) (pol 4 5 6)) (mypos 1.00 2.00 0.50) (myorien 90.00))(HJ (n hj1) (ax 0.00))")
        self.assertEqual(two_agents.comparable(m),
                         "(GS (t 0.00) (pm BeforeKickOff))(See (mypos 1.00 2.00 0.50) "
                         "(myorien 90.00))(HJ (n hj1) (ax 0.00))")


if __name__ == "__main__":
    if len(sys.argv) < 2:
        sys.exit("usage: two_agents_test.py SIMSERVER_LITE_EXECUTABLE")
    EXE = sys.argv.pop(1)
    unittest.main()
