#!/usr/bin/python3
"""rc3d.experiments.localisation: the per-run figures and the table, on made-up reports."""
import unittest

from rc3d.experiments import localisation


def report(rms_m, max_m, rms_deg=0.1, max_deg=0.5, odo=1.0, final=None, falls=0):
    return {"completed": True, "falls": falls, "final_position_error_m": final,
            "localisation": {"estimate_walking": {"rms_m": rms_m, "max_m": max_m,
                                                  "rms_deg": rms_deg, "max_deg": max_deg},
                             "odometry": {"rms_m": odo}, "truth": "ground truth"}}


class RunRecord(unittest.TestCase):
    def test_takes_the_walking_figures(self):
        rec = localisation.run_record(report(0.02, 0.07, 0.3, 1.2, odo=0.5, final=0.05))
        self.assertEqual((rec["rms_m"], rec["max_m"], rec["rms_deg"], rec["max_deg"]),
                         (0.02, 0.07, 0.3, 1.2))
        self.assertEqual((rec["odometry_rms_m"], rec["final_error_m"]), (0.5, 0.05))

    def test_an_incomplete_run_is_an_error_not_a_zero(self):
        bad = report(0.02, 0.07)
        bad["completed"] = False
        bad["agent_error"] = "server closed"
        self.assertEqual(localisation.run_record(bad), {"error": "server closed"})
        self.assertIn("error", localisation.run_record({"completed": True}))


class Summary(unittest.TestCase):
    def test_medians_of_rms_and_max_of_max(self):
        runs = [localisation.run_record(report(r, m, final=f))
                for r, m, f in ((0.01, 0.05, 0.04), (0.03, 0.20, 0.09), (0.02, 0.06, 0.06))]
        runs.append({"error": "no figures"})
        s = localisation.summarise(runs)
        self.assertEqual((s["runs"], s["ok"]), (4, 3))
        self.assertAlmostEqual(s["rms_m"], 0.02)
        self.assertAlmostEqual(s["max_m"], 0.20)
        self.assertEqual(s["final_error_m"], [0.04, 0.09])

    def test_no_good_run(self):
        self.assertEqual(localisation.summarise([{"error": "x"}]), {"runs": 1, "ok": 0})

    def test_table_rows(self):
        s = {"paper-scenario-1": localisation.summarise(
                [localisation.run_record(report(0.03, 0.07, final=0.05))]),
             "table2-turn": {"runs": 2, "ok": 0}}
        text = localisation.table(s, "here")
        self.assertIn("| `paper-scenario-1` | 1/1 | 0.030 / 0.070 | 0.10 / 0.50 | 1.00 | "
                      "0.050-0.050 | 0 |", text)
        self.assertIn("| `table2-turn` | 0/2 | - |", text)


if __name__ == "__main__":
    unittest.main()
