#!/usr/bin/python3
"""rc3d.experiments.get_up: one induced fall measured from made-up agent and truth rows."""
import csv
import os
import tempfile
import unittest

from rc3d.experiments import get_up

UP, DOWN = (0.33, 2.0), (0.08, 88.0)


def rows(spec):
    """spec: [(until_s, fall_state, motion, truth)] -> one row per 20 ms cycle from 3 s."""
    out, t, i = [], 3.0, 0
    for until, state, motion, gt in spec:
        while t < until - 1e-9:
            out.append({"t_s": round(t, 2), "fall_state": state, "motion": motion, "gt": gt})
            i += 1
            t = 3.0 + 0.02 * i
    return out


class MeasureFall(unittest.TestCase):
    def test_got_up_and_walked(self):
        r = get_up.measure_fall(rows([(3.5, 0, "fall", UP), (5.0, 2, "lying", DOWN),
                                      (7.9, 2, "get_up_front", DOWN), (8.0, 0, "get_up_front", UP),
                                      (10.0, 0, "walk", UP)]))
        self.assertTrue(r["success"], r["reason"])
        self.assertAlmostEqual(r["fallen_s"], 3.5)
        self.assertAlmostEqual(r["time_to_standing_s"], 4.4)
        self.assertAlmostEqual(r["time_to_walking_s"], 4.5)
        self.assertAlmostEqual(r["get_up_s"], 3.0)
        self.assertEqual(r["get_up_attempts"], 1)
        self.assertFalse(r["fell_again"])

    def test_walking_while_still_down_is_a_failure(self):
        r = get_up.measure_fall(rows([(3.5, 0, "fall", UP), (5.0, 2, "lying", DOWN),
                                      (6.0, 0, "walk", DOWN), (8.0, 0, "walk", UP)]))
        self.assertFalse(r["success"])
        self.assertIn("not up", r["reason"])

    def test_no_truth_after_the_run_is_not_a_fall_but_a_real_one_is(self):
        base = [(3.5, 0, "fall", UP), (5.0, 2, "lying", DOWN), (6.0, 2, "get_up_back", UP),
                (8.0, 0, "walk", UP)]
        self.assertFalse(get_up.measure_fall(rows(base + [(8.1, 0, "walk", None)]))["fell_again"])
        self.assertTrue(get_up.measure_fall(rows(base + [(8.5, 0, "walk", DOWN)]))["fell_again"])

    def test_already_down_or_no_fall(self):
        self.assertIn("already down", get_up.measure_fall(rows([(5.0, 2, "lying", DOWN)]))["reason"])
        self.assertIn("did not fall", get_up.measure_fall(rows([(5.0, 0, "walk", UP)]))["reason"])


class ServerRun(unittest.TestCase):
    def test_scene_graph_every_other_cycle_pairs_with_every_agent_row(self):
        with tempfile.TemporaryDirectory() as d:
            with open(os.path.join(d, "scene_graph.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t_s", "torso_x_m", "torso_y_m", "torso_z_m", "yaw_rad", "tilt_deg"])
                for k in range(0, 50, 2):
                    w.writerow([k * 0.02 + 0.0012, 0, 0, 0.33 if k < 30 else 0.1, 0,
                                3 if k < 30 else 80])
            with open(os.path.join(d, "agent.csv"), "w", newline="") as f:
                w = csv.writer(f)
                w.writerow(["t_s", "fall_state", "motion"])
                for k in range(1, 50):
                    w.writerow([k * 0.02, 0, "walk"])
            got = get_up.read_server_run(d)
        self.assertEqual(len(got), 49)
        self.assertTrue(all(r["gt"] is not None for r in got))
        self.assertTrue(get_up.is_up(got[10]))
        self.assertFalse(get_up.is_up(got[40]))


if __name__ == "__main__":
    unittest.main()
