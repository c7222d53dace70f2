#!/usr/bin/python3
"""The walk optimizer (rc3d.optimize): its maths alone, then a real two-worker
Dask LocalCluster through a tiny optimization.

usage: optimizer_test.py BUILD_DIR [unit|cluster]   (PYTHONPATH=python)
"""

import csv
import json
import os
import pickle
import subprocess
import sys
import tempfile
import unittest
import zipfile

from rc3d.optimize import objectives, space, workers
from rc3d.paths import REPO_ROOT, module_command, python_env

BUILD = None


def upright(score):
    return {"score": score, "fell": False, "speeds": {"forward": score}}


def fallen(done):
    return {"score": None, "fell": True, "done": done, "speeds": {}}


class Objectives(unittest.TestCase):
    def test_a_fall_scores_worse_than_any_upright_run(self):
        slowest = objectives.fitness([upright(objectives.UPRIGHT_FLOOR)] * 3)
        for runs in ([fallen(1.0)] + [upright(2.0)] * 9, [fallen(0.0)] * 3, [fallen(1.0)]):
            self.assertLess(objectives.fitness(runs), slowest)

    def test_earlier_and_more_falls_are_worse(self):
        late = objectives.fitness([fallen(0.9), upright(0.5), upright(0.5)])
        early = objectives.fitness([fallen(0.1), upright(0.5), upright(0.5)])
        more = objectives.fitness([fallen(0.9), fallen(0.9), upright(0.5)])
        self.assertLess(early, late)
        self.assertLess(more, late)

    def test_upright_fitness_is_the_mean_score(self):
        self.assertAlmostEqual(objectives.fitness([upright(0.6), upright(0.8)]), 0.7)

    def test_speed_along_the_command(self):
        # 1 m/s along +x for 5 s, heading +x: a forward command scores 1, a left command 0.
        rows = [{"t_s": t / 10, "torso_x_m": t / 10, "torso_y_m": 0.0, "torso_z_m": 0.33,
                 "yaw_rad": 0.0} for t in range(60)]
        fwd = objectives.score_run("forward", rows, [("forward", 1.0, 5.0, (0.5, 0, 0))])
        side = objectives.score_run("side", rows, [("side", 1.0, 5.0, (0, 0.5, 0))])
        self.assertAlmostEqual(fwd["score"], 1.0, places=6)
        self.assertAlmostEqual(side["score"], 0.0, places=6)
        rows[30]["torso_z_m"] = 0.2
        down = objectives.score_run("forward", rows, [("forward", 1.0, 5.0, (0.5, 0, 0))])
        self.assertTrue(down["fell"])
        self.assertAlmostEqual(down["fell_at_s"], 3.0)

    def test_turn_counts_the_turn_and_charges_drift(self):
        rows = [{"t_s": t / 10, "torso_x_m": 0.0, "torso_y_m": 0.0, "torso_z_m": 0.33,
                 "yaw_rad": ((t / 10 * 2.0 + 3.14159) % 6.28318) - 3.14159} for t in range(60)]
        spot = objectives.score_run("turn", rows, [("turn", 1.0, 5.0, (0, 0, 2.0))])
        self.assertAlmostEqual(spot["score"], 2.0, places=3)
        for r in rows:
            r["torso_x_m"] = r["t_s"] * 0.5
        walking = objectives.score_run("turn", rows, [("turn", 1.0, 5.0, (0, 0, 2.0))])
        self.assertAlmostEqual(walking["score"], 1.5, places=3)

    def test_omni_switches_through_every_direction_without_a_stop(self):
        defaults = {"planner.max_vx_mps": 0.8, "planner.max_vx_back_mps": 0.6,
                    "planner.max_vy_mps": 0.5, "planner.max_omega_radps": 4.0}
        cmds = objectives.commands("omni", {}, defaults)
        self.assertEqual(list(cmds), ["forward", "side", "backward", "side-right", "turn",
                                      "diagonal"])
        self.assertEqual(cmds["turn"], (0.0, 0.0, 3.0))  # capped at 3 rad/s
        text, windows = objectives.scenario_yaml("omni", cmds, segment_s=3.0)
        self.assertEqual(text.count("action: stop"), 2)  # at the start and the end only
        self.assertEqual([w[1:3] for w in windows][:2], [(2.0, 4.0), (5.0, 7.0)])
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "omni.yaml")
            with open(path, "w") as f:
                f.write(text)
            check = subprocess.run([os.path.join(BUILD, "scenarios", "rc3d-scenario"), "check",
                                    path], capture_output=True, text=True)
        self.assertEqual(check.returncode, 0, check.stderr)
        # Every segment counts against the best Table 2 figure of its direction.
        rows = [{"t_s": t / 10, "torso_x_m": 0.0, "torso_y_m": 0.0, "torso_z_m": 0.33,
                 "yaw_rad": 0.0} for t in range(200)]
        still = objectives.score_run("omni", rows, windows)
        self.assertAlmostEqual(still["score"], 0.0, places=6)

    def test_scenario_commands_the_candidates_top_speed(self):
        cmds = objectives.commands("forward", {"planner.max_vx_mps": 0.9}, {})
        text, windows = objectives.scenario_yaml("forward", cmds, walk_s=6.0)
        self.assertIn("vx_mps: 0.900000", text)
        self.assertEqual(windows[0][1:3], (3.0, 7.0))


class Space(unittest.TestCase):
    def setUp(self):
        self.bounds = space.param_spec_bounds(
            space.dump_params(os.path.join(BUILD, "walk", "rc3d-walk-csv")))

    def test_every_declared_range_is_inside_its_param_spec(self):
        self.assertIn("planner.step_period_s", self.bounds)
        self.assertEqual(self.bounds["planner.step_period_s"], (0.05, 1.0))
        for motion in space.MOTION_KEYS:
            sp = space.Space(motion, self.bounds)
            for key, (lo, hi) in sp.ranges.items():
                slo, shi = self.bounds[key]
                self.assertTrue(slo <= lo < hi <= shi, f"{motion} {key}")

    def test_a_range_outside_param_spec_is_refused(self):
        bounds = dict(self.bounds)
        bounds["planner.step_period_s"] = (0.2, 1.0)
        with self.assertRaisesRegex(space.SpaceError, "step_period_s.*outside"):
            space.Space("forward", bounds)
        with self.assertRaisesRegex(space.SpaceError, "unknown motion"):
            space.Space("moonwalk", self.bounds)

    def test_decode_inverts_encode(self):
        sp = space.Space("side", self.bounds)
        values = sp.decode([0.25] * len(sp))
        again = sp.decode(sp.encode(values))
        for k in sp.keys:
            self.assertAlmostEqual(values[k], again[k])


class Workers(unittest.TestCase):
    """What a worker of --scheduler gets: the package as a zip it imports from."""

    def test_the_zip_holds_the_package_and_imports_from_nothing_else(self):
        with tempfile.TemporaryDirectory() as d:
            path = workers.package_zip(d)
            names = zipfile.ZipFile(path).namelist()
            for need in ("rc3d/__init__.py", "rc3d/optimize/evaluate.py",
                         "rc3d/runner/episode.py", "rc3d/wire.py"):
                self.assertIn(need, names)
            self.assertFalse([n for n in names if "__pycache__" in n or not n.endswith(".py")])
            # Only the zip on the path (upload_file puts it on the worker's sys.path).
            probe = "import rc3d.optimize.evaluate as e; print(e.__file__)"
            proc = subprocess.run([sys.executable, "-c", probe], cwd=d,
                                  env=dict(os.environ, PYTHONPATH=path),
                                  capture_output=True, text=True, timeout=60)
            self.assertEqual(proc.returncode, 0, proc.stderr)
            self.assertTrue(proc.stdout.startswith(path), proc.stdout)


def optimize(*args):
    proc = subprocess.run(module_command("rc3d.optimize", *args, "--build", BUILD,
                                         "--no-progress"),
                          capture_output=True, text=True, timeout=600, env=python_env())
    print(proc.stdout[-2000:], proc.stderr[-2000:])
    return proc


def history(directory):
    with open(os.path.join(directory, "history.csv")) as f:
        return list(csv.DictReader(f))


class Cluster(unittest.TestCase):
    """Two generations of short episodes on a real two-worker LocalCluster."""

    def setUp(self):
        self.scratch = tempfile.TemporaryDirectory(prefix="rc3d-optimize-test-")
        self.addCleanup(self.scratch.cleanup)

    def test_two_workers_checkpoint_resume_and_best_yaml(self):
        tmp = self.scratch.name
        common = ["forward", "--population", "4", "--seeds", "2", "--walk-seconds", "2",
                  "--workers", "2", "--remeasure-seeds", "0"]
        whole = os.path.join(tmp, "whole")
        proc = optimize(*common, "--generations", "2", "--results", whole,
                        "--remeasure-seeds", "1", "--finalists", "2")
        self.assertEqual(proc.returncode, 0)
        d = os.path.join(whole, "optimize", "forward")
        with open(os.path.join(d, "checkpoint.pkl"), "rb") as f:
            state = pickle.load(f)
        self.assertEqual(state["generation"], 2)
        self.assertEqual(state["evaluations"], 2 * 4 * 2)
        self.assertEqual(len(state["workers_seen"]), 2, f"episodes ran on both workers "
                         f"({state['workers_seen']})")
        rows = history(d)
        self.assertEqual(len(rows), 8)
        for name in ("best.yaml", "fitness.png", "history.csv"):
            self.assertGreater(os.path.getsize(os.path.join(d, name)), 100, name)
        # best.yaml is a valid walk parameter file: the agent walks with it.
        best = os.path.join(d, "best.yaml")
        ep = subprocess.run([os.path.join(BUILD, "optimize", "rc3d-episode"), "--scenario",
                             "tests/scenarios/files/stand-2s.yaml", "--walk-params", best],
                            cwd=REPO_ROOT, capture_output=True, text=True, timeout=120)
        self.assertEqual(ep.returncode, 0, ep.stderr)
        top = max(float(r["fitness"]) for r in rows)
        self.assertIn(f"Fitness {top:.4f}", open(best).read())
        # The winner re-measured by the Table 2 protocol on an unseen seed (101).
        with open(os.path.join(d, "remeasure.json")) as f:
            remeasured = json.load(f)
        self.assertEqual(remeasured["seeds"], [101])
        self.assertEqual(len(remeasured["attempts"][0]), remeasured["finalists"])
        first = remeasured["attempts"][0][0]["table2"]["table2-forward"]
        self.assertEqual(len(first["falls"]), 1)
        fits = [f["fitness"] for f in remeasured["attempts"][0]]
        self.assertEqual(fits, sorted(fits, reverse=True))
        self.assertIn("Re-measured by the Table 2 protocol", open(best).read())

        # One generation, then --resume to two: the same history, bit for bit.
        split = os.path.join(tmp, "split")
        self.assertEqual(optimize(*common, "--generations", "1", "--results", split).returncode, 0)
        sd = os.path.join(split, "optimize", "forward")
        self.assertEqual(len(history(sd)), 4)
        wrong = optimize("side", "--generations", "2", "--resume", sd)
        self.assertEqual(wrong.returncode, 2)
        self.assertIn("holds a 'forward' run", wrong.stderr)
        self.assertEqual(optimize(*common, "--generations", "2", "--resume", sd).returncode, 0)
        resumed = history(sd)
        key = lambda r: {k: v for k, v in r.items() if k != "wall_s"}  # noqa: E731
        self.assertEqual([key(r) for r in resumed], [key(r) for r in rows])

    def test_bad_input_is_a_clear_error(self):
        proc = optimize("forward", "--resume", "/nonexistent/run", "--workers", "1")
        self.assertEqual(proc.returncode, 2)
        self.assertIn("cannot read checkpoint.pkl", proc.stderr)
        proc = optimize("moonwalk")
        self.assertEqual(proc.returncode, 2)
        self.assertIn("invalid choice", proc.stderr)
        proc = optimize("forward", "--population", "1")
        self.assertEqual(proc.returncode, 2)
        proc = optimize("forward", "--scheduler", "tcp://127.0.0.1:1", "--generations", "1",
                        "--scheduler-timeout", "2")
        self.assertEqual(proc.returncode, 2)
        self.assertIn("cannot reach the Dask scheduler", proc.stderr)


if __name__ == "__main__":
    if len(sys.argv) < 2:
        print(__doc__)
        sys.exit(2)
    BUILD = os.path.abspath(sys.argv[1])
    which = sys.argv[2] if len(sys.argv) > 2 else "unit"
    suites = {"unit": (Objectives, Space, Workers), "cluster": (Cluster,)}[which]
    loader = unittest.TestLoader()
    suite = unittest.TestSuite([loader.loadTestsFromTestCase(c) for c in suites])
    result = unittest.TextTestRunner(verbosity=2).run(suite)
    sys.exit(0 if result.wasSuccessful() else 1)
