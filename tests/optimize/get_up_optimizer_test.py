#!/usr/bin/python3
"""./run optimize get-up (rc3d.optimize.get_up): the shortened scenarios, the cost of
a fall, the search space against the agent's parameter keys, and one candidate
evaluated in process as a Dask task would.

usage: get_up_optimizer_test.py BUILD_DIR   (PYTHONPATH=python)
"""
import csv
import os
import sys
import tempfile
import unittest

import yaml

from rc3d.optimize import get_up
from rc3d.optimize.key_values import read_key_values as read_params
from rc3d.optimize.space import decode, encode

BUILD = None


def fall(success=True, attempts=1, fell_again=False, walking_s=3.0):
    return {"success": success, "get_up_attempts": attempts, "fell_again": fell_again,
            "time_to_walking_s": walking_s}


class Pieces(unittest.TestCase):
    def test_the_short_scenario_keeps_the_start_and_spaces_the_falls(self):
        text, times = get_up.short_scenario("back", 3)
        scn = yaml.safe_load(text)
        self.assertEqual(times, [3.0, 10.0, 17.0])
        falls = [e for e in scn["timeline"] if e.get("action") == "fall"]
        self.assertEqual([e["t_s"] for e in falls], times)
        self.assertTrue(all(e["direction"] == "back" for e in falls))
        self.assertEqual([e["t_s"] for e in scn["timeline"] if e.get("action") != "fall"], [0, 1])
        self.assertEqual(scn["duration_s"], 24.0)

    def test_no_fall_count_means_the_bundled_scenario(self):
        text, times = get_up.short_scenario("front", None)
        self.assertEqual(times, [3, 13, 23, 33, 43, 53])
        self.assertEqual(yaml.safe_load(text), get_up.bundled_scenario("front"))

    def test_only_a_first_attempt_that_stays_up_costs_its_time(self):
        self.assertEqual(get_up.fall_cost_s(fall(walking_s=2.4)), 2.4)
        for bad in (fall(success=False), fall(attempts=2, walking_s=7.0),
                    fall(fell_again=True), fall(success=False, attempts=0, walking_s=None)):
            self.assertEqual(get_up.fall_cost_s(bad), get_up.FAIL_COST_S)
        s = get_up.summary([fall(walking_s=2.0), fall(walking_s=3.0), fall(success=False)])
        self.assertAlmostEqual(s["cost_s"], (2.0 + 3.0 + get_up.FAIL_COST_S) / 3)
        self.assertEqual((s["first_attempt"], s["falls"]), (2, 3))
        self.assertEqual(s["median_walking_s"], 2.5)
        # One failure in 16 falls costs more than 0.4 s slower on every one.
        slow = get_up.summary([fall(walking_s=3.4)] * 16)["cost_s"]
        one_bad = get_up.summary([fall(walking_s=3.0)] * 15 + [fall(success=False)])["cost_s"]
        self.assertGreater(one_bad, slow)

    def test_encode_decode_round_trip(self):
        values = {k: lo + 0.3 * (hi - lo) for k, (lo, hi) in get_up.SPACE.items()}
        back = decode(get_up.SPACE, encode(get_up.SPACE, values))
        for k in values:
            self.assertAlmostEqual(back[k], values[k])

    def test_tuning_seeds_only(self):
        with self.assertRaises(SystemExit):
            get_up.parse_args(["--seeds", "1001-1002"])
        self.assertEqual(get_up.parse_args(["--seeds", "11-13"]).seeds, [11, 12, 13])


class WithTheBuild(unittest.TestCase):
    def test_every_searched_key_is_a_get_up_parameter_and_its_start_in_range(self):
        start = get_up.start_values(BUILD, None, None)
        for k, (lo, hi) in get_up.SPACE.items():
            self.assertIn(k, start)
            self.assertLessEqual(lo, start[k], k)
            self.assertLessEqual(start[k], hi, k)

    def test_a_params_file_goes_over_the_built_in_start_and_best_txt_reads_back(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "p.txt")
            with open(path, "w") as f:
                f.write("# start\nsquat_s: 0.5\n")
            start = get_up.start_values(BUILD, 4, path)
            self.assertEqual(start["squat_s"], 0.5)
            self.assertEqual(start["squat_arms_deg"], -30)  # type 4's own
            self.assertNotEqual(get_up.start_values(BUILD, None, None)["squat_arms_deg"], -30)
            entry = {"generation": 0, "candidate": 3, "values": start, "cost_s": 2.5,
                     "first_attempt": 12, "falls": 12, "median_walking_s": 2.5,
                     "max_walking_s": 2.6}
            get_up.write(d, [entry], entry)
            with open(os.path.join(d, "best.txt")) as f:
                self.assertEqual(read_params(f.read()), start)
            with open(os.path.join(d, "history.csv")) as f:
                rows = list(csv.DictReader(f))
            self.assertEqual((len(rows), rows[0]["candidate"], rows[0]["squat_s"]), (1, "3", "0.5"))

    def test_one_candidate_in_process(self):
        values = get_up.start_values(BUILD, None, None)
        out = get_up.evaluate({"build": BUILD, "values": values, "direction": "front",
                               "seed": 11, "falls": 1, "robot_type": None, "candidate": 7})
        self.assertEqual(out["error"], "")
        self.assertEqual((out["candidate"], len(out["falls"])), (7, 1))
        self.assertLess(get_up.fall_cost_s(out["falls"][0]), get_up.FAIL_COST_S)
        # A shape that cannot stand (legs straight in the squat) fails and costs the penalty.
        values.update(squat_hip_deg=0.0, squat_knee_deg=0.0, squat_ankle_deg=0.0,
                      half_hip_deg=0.0, half_knee_deg=0.0, half_ankle_deg=0.0)
        bad = get_up.evaluate({"build": BUILD, "values": values, "direction": "front",
                               "seed": 11, "falls": 1, "robot_type": None, "candidate": 8})
        self.assertEqual(get_up.fall_cost_s(bad["falls"][0]), get_up.FAIL_COST_S)


if __name__ == "__main__":
    BUILD = os.path.abspath(sys.argv.pop(1))
    unittest.main()
