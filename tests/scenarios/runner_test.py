#!/usr/bin/python3
"""Unit tests of the runner (ctest label unit; PYTHONPATH=python): speeds, turns,
return to start, falls and stand checks on synthetic tracks, the rc3dGT parser,
the scene-graph tracker on a hand-written tree, the framing, the seed lists and their
uses, the bench's held-out count, the
agent log's columns and the kick-off rule."""

import argparse
import math
import os
import tempfile
import unittest

from rc3d import held_out, seeds, wire
from rc3d.runner import agent_log, falls, kickoff
from rc3d.runner.errors import RunnerError
from rc3d.runner.geometry import torso_angles, unwrap
from rc3d.runner.ground_truth import parse_gt
from rc3d.runner.localisation import agent_at, clock_shift_s, localisation_metrics
from rc3d.runner.metrics import compute_metrics
from rc3d.runner.scene import SceneTracker


def scenario(measure, timeline=None):
    return {"measure": measure, "timeline": timeline or [
        {"t_s": 0, "action": "walk", "vx_mps": 0, "vy_mps": 0, "omega_dps": 0},
        {"t_s": 1, "action": "walk", "vx_mps": 0.5, "vy_mps": 0, "omega_dps": 0}]}


def truth(track, z=0.35):
    return [{"t_s": t, "torso_x_m": x, "torso_y_m": y, "torso_z_m": z, "yaw_rad": yaw,
             "roll_rad": 0.0, "pitch_rad": 0.0} for t, x, y, yaw in track]


class Metrics(unittest.TestCase):
    def test_speed_over_the_window_along_the_heading(self):
        # Facing +y (yaw 90 deg), walking forward at 0.4 m/s from t = 1 s.
        track = [(i * 0.02, -3.0, 1.0 + max(0.0, i * 0.02 - 1.0) * 0.4, math.pi / 2)
                 for i in range(0, 1201)]
        m = compute_metrics(scenario({"speed": {"from_s": 2, "to_s": 22}}), track,
                                        truth(track), [], {"falls": 0}, "test")
        self.assertAlmostEqual(m["speed_mps"], 0.4, places=3)
        self.assertAlmostEqual(m["speed_along_command_mps"], 0.4, places=3)
        self.assertAlmostEqual(m["distance_m"], 0.4 * 23, delta=0.05)
        self.assertEqual(m["falls"], 0)

    def test_no_speed_from_a_run_that_stopped_in_the_window(self):
        track = [(i * 0.02, i * 0.01, 0.0, 0.0) for i in range(0, 400)]  # ends at 8 s
        m = compute_metrics(scenario({"speed": {"from_s": 2, "to_s": 22}}), track,
                                        [], [], {"falls": 1}, "test")
        self.assertIsNone(m["speed_mps"])
        self.assertTrue(m["speed_window_incomplete"])
        self.assertAlmostEqual(m["speed_until_stop_mps"], 0.5, places=2)
        self.assertEqual(m["falls"], 1)

    def test_turn_time_for_n_full_turns(self):
        rate = math.radians(90)  # 90 deg/s: 2 turns take 8 s
        track = [(i * 0.02, 0.0, 0.0, math.remainder(max(0.0, i * 0.02 - 1) * rate, 2 * math.pi))
                 for i in range(0, 700)]
        rows = truth(track)
        yaws = unwrap([r["yaw_rad"] for r in rows])
        track = [(r["t_s"], r["torso_x_m"], r["torso_y_m"], y) for r, y in zip(rows, yaws)]
        m = compute_metrics(scenario({"turn": {"turns": 2, "from_s": 1}}), track,
                                        rows, [], {"falls": 0}, "test")
        self.assertAlmostEqual(m["turn_time_s"], 8.0, delta=0.03)
        self.assertAlmostEqual(m["turn_dps"], 90.0, delta=0.5)

    def test_return_to_start_and_falls_from_ground_truth(self):
        track = [(0.0, -5.0, 1.0, 0.0), (5.0, -3.0, 1.0, 0.0), (10.0, -4.8, 1.1, 0.0)]
        rows = truth(track)
        rows[1]["torso_z_m"] = 0.1  # lying in the middle
        m = compute_metrics(scenario({"return_to_start": {"max_error_m": 0.3}}),
                                        track, rows, [], {"falls": 0}, "test")
        self.assertAlmostEqual(m["final_position_error_m"], math.hypot(0.2, 0.1), places=4)
        self.assertTrue(m["returned_to_start"])
        self.assertEqual(m["falls_ground_truth"], 1)
        self.assertEqual(m["falls"], 1)

    def test_stand_at_end(self):
        track = [(i * 0.02, 0.0, 0.0, 0.0) for i in range(0, 200)]
        rows = truth(track)
        m = compute_metrics(scenario({"stand_at_end": True}), track, rows, [],
                                        {"falls": 0}, "test")
        self.assertTrue(m["stand_at_end"]["stable"])
        moving = [(t, t * 0.2, 0.0, 0.0) for t, *_ in track]
        m = compute_metrics(scenario({"stand_at_end": True}), moving, truth(moving),
                                        [], {"falls": 0}, "test")
        self.assertFalse(m["stand_at_end"]["stable"])


class Localisation(unittest.TestCase):
    """The agent's pose (est_*) and odometry (odo_*) against the truth, per cycle."""

    @staticmethod
    def agent_rows(track, est_offset_m, odo_offset_m, shift_cycles=0):
        # Agent row k describes the truth at cycle k - shift_cycles.
        rows = []
        for i, (t, x, y, yaw) in enumerate(track):
            rows.append({"t_s": t + shift_cycles * 0.02, "yaw_rad": yaw,
                         "est_x_m": x + est_offset_m, "est_y_m": y, "est_yaw_rad": yaw,
                         "odo_x_m": x, "odo_y_m": y + odo_offset_m, "odo_yaw_rad": yaw + 0.1,
                         "cmd_vx_mps": 0.5 if t >= 1 else 0.0, "cmd_vy_mps": 0.0,
                         "cmd_omega_radps": 0.0})
        return rows

    def test_errors_of_the_estimate_and_the_odometry(self):
        track = [(i * 0.02, -5.0 + 0.01 * i, 0.0, 0.002 * i) for i in range(1, 500)]
        loc = localisation_metrics(truth(track), self.agent_rows(track, 0.03, 0.4))
        self.assertAlmostEqual(loc["estimate"]["rms_m"], 0.03, places=4)
        self.assertAlmostEqual(loc["estimate"]["rms_deg"], 0.0, places=6)
        self.assertAlmostEqual(loc["odometry"]["max_m"], 0.4, places=4)
        self.assertAlmostEqual(loc["odometry"]["rms_deg"], math.degrees(0.1), places=3)
        # While walking: only the cycles with a command (t >= 1 s).
        self.assertEqual(loc["estimate_walking"]["samples"], len([t for t in track if t[0] >= 1]))
        self.assertIsNone(localisation_metrics([], self.agent_rows(track, 0, 0)))

    def test_clock_shift_lines_up_the_gyro_heading(self):
        # Turning at 3 rad/s: the agent's clock runs two cycles ahead of the truth's.
        track = [(i * 0.02, 0.0, 0.0, math.remainder(0.06 * i, 2 * math.pi))
                 for i in range(1, 400)]
        rows = self.agent_rows(track, 0.0, 0.0, shift_cycles=2)
        shift = clock_shift_s(truth(track), rows)
        self.assertAlmostEqual(shift, 0.04)
        aligned = localisation_metrics(truth(track), rows, shift)
        unaligned = localisation_metrics(truth(track), rows)
        self.assertLess(aligned["estimate"]["rms_deg"], 1e-6)
        self.assertAlmostEqual(unaligned["estimate"]["rms_deg"], math.degrees(0.12), places=3)

    def test_a_half_cycle_offset_is_found_and_interpolated(self):
        # The truth comes every other cycle and shows the robot 0.03 s later than its
        # label; the gyro heading has its own zero. Snapping to whole cycles would
        # leave up to 0.4 deg of this turn (up to 0.8 rad/s).
        def heading(t):
            return 1.6 * math.sin(0.5 * t)
        rows = [{"t_s": i * 0.02, "yaw_rad": heading(i * 0.02) + 0.7, "est_x_m": 0.0,
                 "est_y_m": 0.0, "est_yaw_rad": heading(i * 0.02), "cmd_vx_mps": 0.0,
                 "cmd_vy_mps": 0.0, "cmd_omega_radps": 0.8} for i in range(1, 1000)]
        truth_rows = [{"t_s": k * 0.04, "torso_x_m": 0.0, "torso_y_m": 0.0,
                       "yaw_rad": heading(k * 0.04 + 0.03)} for k in range(1, 490)]
        shift = clock_shift_s(truth_rows, rows)
        self.assertAlmostEqual(shift, 0.03)
        loc = localisation_metrics(truth_rows, rows, shift)
        self.assertLess(loc["estimate"]["max_deg"], 0.01)
        snapped = localisation_metrics(truth_rows, rows, 0.04)
        self.assertGreater(snapped["estimate"]["max_deg"], 0.4)

    def test_agent_at_interpolates_the_pose_the_short_way(self):
        by = {10: {"t_s": 0.2, "est_x_m": 1.0, "est_yaw_rad": 3.1, "fall_state": 0},
              11: {"t_s": 0.22, "est_x_m": 2.0, "est_yaw_rad": -3.1, "fall_state": 2}}
        mid = agent_at(by, 0.21)
        self.assertAlmostEqual(mid["est_x_m"], 1.5)
        self.assertAlmostEqual(abs(mid["est_yaw_rad"]), math.pi, places=6)
        self.assertEqual(mid["fall_state"], 0)
        self.assertIs(agent_at(by, 0.2), by[10])
        self.assertIsNone(agent_at(by, 0.23))


class GroundTruthStream(unittest.TestCase):
    def test_parse_and_angles(self):
        c, s = math.cos(math.radians(-45)), math.sin(math.radians(-45))  # yaw -90 about z
        msg = ("(rc3dGT (t 3.140000) (agent (team left) (unum 1) (torso -1.0 2.0 0.35 "
               f"{c} 0 0 {s}) (com -1.0 2.0 0.27) (lfoot -1.0 2.05 0.01 0.0 1) "
               "(rfoot -1.0 1.95 0.01 0.0 0)) (ball 0 0 0.042))")
        t, agents = parse_gt(msg)
        self.assertAlmostEqual(t, 3.14)
        a = agents[("left", 1)]
        self.assertEqual(a["torso"], [-1.0, 2.0, 0.35])
        self.assertEqual(a["lfoot"][4], 1.0)
        yaw, roll, pitch = torso_angles(a["q"])
        # Torso forward (+y) rotated by -90 deg about z points along world +x: yaw 0.
        self.assertAlmostEqual(yaw, 0.0, places=6)
        self.assertAlmostEqual(roll, 0.0, places=6)
        self.assertAlmostEqual(pitch, 0.0, places=6)
        # Lean forward 10 deg: rotation about the torso's x (right) axis by -10 deg.
        q = (math.cos(math.radians(-5)), math.sin(math.radians(-5)), 0.0, 0.0)
        self.assertAlmostEqual(torso_angles(q)[2], math.radians(10), places=6)


class SceneGraph(unittest.TestCase):
    FULL = ("((time 0)(play_mode 0))(RSG 0 1)((nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)"
            "(nd StaticMesh (load models/soccerball.obj)))"
            "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 -2 3 0.3 1)"
            "(nd TRF (SLT 0 1 0 0 -1 0 0 0 0 0 1 0 0 0 0 1)"
            "(nd StaticMesh (load models/naobody0.obj) (resetMaterials matNum1 matLeft)))))")
    UPDATE = ("((time 1.5)(play_mode 3))(RDS 0 1)((nd)(nd (SLT 0 1 0 0 -1 0 0 0 0 0 1 0 "
              "-1 3.5 0.31 1)(nd)))")

    def test_full_state_then_update(self):
        t = SceneTracker("left", 1)
        self.assertTrue(t.feed(self.FULL))
        x, y, z, yaw = t.torso()
        self.assertEqual((x, y, z), (-2.0, 3.0, 0.3))
        # The mesh's rotation-only offset is skipped: identity torso faces +y (yaw 90 deg).
        self.assertAlmostEqual(yaw, math.pi / 2)
        self.assertTrue(t.feed(self.UPDATE))
        x, y, z, yaw = t.torso()
        self.assertEqual((x, y, z), (-1.0, 3.5, 0.31))
        self.assertAlmostEqual(yaw, math.pi)  # forward axis (column 1) now -x
        self.assertEqual(t.game_time_s, 1.5)
        self.assertEqual(t.play_mode, 3)
        self.assertIsNone(SceneTracker("right", 1).feed(self.FULL) and
                          SceneTracker("right", 1).torso())

    def test_tilt_of_the_torso(self):
        t = SceneTracker("left", 1)
        t.feed(self.FULL)
        self.assertAlmostEqual(t.torso_tilt_deg(), 0.0)
        c, s = math.cos(math.radians(30)), math.sin(math.radians(30))
        # The torso pitched 30 deg about the field x axis (its up axis leans to -y).
        t.feed("((time 2)(play_mode 3))(RDS 0 1)((nd)(nd (SLT 1 0 0 0 0 %f %f 0 0 %f %f 0 "
               "-1 3.5 0.2 1)(nd)))" % (c, s, -s, c))
        self.assertAlmostEqual(t.torso_tilt_deg(), 30.0, places=4)
        self.assertIsNone(SceneTracker("left", 2).torso_tilt_deg())

    def test_other_robot_and_bad_input(self):
        t = SceneTracker("left", 2)
        t.feed(self.FULL)
        self.assertIsNone(t.torso())
        self.assertFalse(t.feed("((time 0)(RSG 0 1)"))
        self.assertEqual(t.errors, 1)


class Falls(unittest.TestCase):
    def test_one_fall_per_time_down_from_playon_on(self):
        z = [0.35, 0.1, 0.26, 0.1, 0.35, 0.35, 0.2, 0.2]  # 0.26: not up again (margin)
        rows = [{"t_s": -1.0, "torso_z_m": 0.1}] + [
            {"t_s": 0.1 * i, "torso_z_m": v} for i, v in enumerate(z)]
        self.assertEqual(falls.count_falls(rows), 2)
        self.assertEqual(falls.count_falls([]), 0)


class Wire(unittest.TestCase):
    def test_frames_cut_from_a_stream_read_in_any_pieces(self):
        stream = wire.frame("(syn)") + wire.frame(b"") + wire.frame("(beam 1 2 3)")
        self.assertEqual(stream[:4], b"\x00\x00\x00\x05")
        for cut in range(len(stream) + 1):
            d = wire.FrameDecoder()
            d.feed(stream[:cut])
            got = d.frames()
            d.feed(stream[cut:])
            got += d.frames()
            self.assertEqual(got, [b"(syn)", b"", b"(beam 1 2 3)"], cut)
        d = wire.FrameDecoder()
        d.feed(wire.frame("(partial)")[:-1])
        self.assertEqual(d.frames(), [])


class Seeds(unittest.TestCase):
    def test_ranges_lists_and_back(self):
        self.assertEqual(seeds.parse_seeds("1-3,7"), [1, 2, 3, 7])
        self.assertEqual(seeds.parse_seeds(" 4 "), [4])
        self.assertEqual(seeds.seeds_text([3, 1, 2, 5, 7, 8]), "1-3,5,7-8")
        self.assertEqual(seeds.seeds_text(seeds.parse_seeds("1-10")), "1-10")

    def test_a_bad_text_names_the_problem(self):
        for bad in ("one", "3-1", "1-", "-2", "1,,2"):
            with self.assertRaises(argparse.ArgumentTypeError) as e:
                seeds.parse_seeds(bad)
            self.assertIn(repr(bad), str(e.exception))

    def test_the_uses_never_share_a_seed(self):
        sets = {"tuning": seeds.TUNING, "remeasure": seeds.REMEASURE,
                "bench": seeds.BENCH, "held-out": seeds.HELD_OUT}
        for a, ra in sets.items():
            for b, rb in sets.items():
                if a < b:
                    self.assertFalse(set(ra) & set(rb), f"{a} and {b} share seeds")
        self.assertGreaterEqual(len(seeds.HELD_OUT), 100)

    def test_a_seed_outside_its_use_is_refused_by_name(self):
        seeds.check_within([1, 2, 3], seeds.TUNING, "tuning")
        with self.assertRaises(ValueError) as e:
            seeds.check_within([98, 99, 100], seeds.TUNING, "tuning")
        self.assertIn("seed 100", str(e.exception))
        with self.assertRaises(ValueError):
            seeds.check_within([1001], seeds.BENCH, "bench")


class HeldOut(unittest.TestCase):
    def test_falls_and_failed_runs_counted_apart(self):
        line = held_out.count_falls("table2-side", {1001: 0, 1002: 2, 1003: "no result",
                                                    1004: 1, 1005: 0})
        self.assertEqual((line["runs"], line["falls"], line["runs_with_falls"]), (4, 3, 2))
        self.assertEqual(line["fell_seeds"], [1002, 1004])
        self.assertEqual(line["errors"], {"1003": "no result"})
        text = held_out.held_out_text({"table2-side": line}, 5, None)[0]
        self.assertIn("seeds 1001-1005", text)
        self.assertIn("side 3 (1 failed)", text)

    def test_more_runs_than_held_out_seeds_is_an_error(self):
        self.assertEqual(held_out.held_out_seeds(3), [1001, 1002, 1003])
        with self.assertRaises(ValueError):
            held_out.held_out_seeds(len(seeds.HELD_OUT) + 1)


class AgentLog(unittest.TestCase):
    def test_read_by_header_names_in_any_order(self):
        cols = list(reversed(agent_log.AGENT_COLUMNS)) + ["extra"]
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "agent.csv")
            with open(path, "w") as f:
                f.write(",".join(cols) + "\n")
                f.write(",".join("walk" if c == "motion" else str(i) for i, c in enumerate(cols))
                        + "\n")
            (row,) = agent_log.read_agent_log(path)
            self.assertEqual(row["t_s"], float(cols.index("t_s")))
            self.assertEqual(row["motion"], "walk")
            self.assertEqual(agent_log.read_agent_log(os.path.join(d, "none.csv")), [])

    def test_a_missing_column_is_an_error_naming_it(self):
        cols = [c for c in agent_log.AGENT_COLUMNS if c != agent_log.CMD_OMEGA]
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "agent.csv")
            with open(path, "w") as f:
                f.write(",".join(cols) + "\n")
            with self.assertRaisesRegex(RunnerError, agent_log.CMD_OMEGA):
                agent_log.read_agent_log(path)

    def test_walk_command(self):
        row = {agent_log.CMD_VX: 0.0, agent_log.CMD_VY: 0.0, agent_log.CMD_OMEGA: 0.0}
        self.assertFalse(agent_log.has_walk_command(row))
        row[agent_log.CMD_OMEGA] = -0.1
        self.assertTrue(agent_log.has_walk_command(row))


class FakeMonitor:
    def __init__(self):
        self.sample, self.scene_pose, self.scene_samples = None, None, []
        self.messages = self.gt_messages = 0

    def latest(self):
        return self.sample

    def latest_scene(self):
        return self.scene_pose


class Kickoff(unittest.TestCase):
    """The settle rule, with a clock the test sets."""

    def setUp(self):
        self.now = 100.0
        self.mon = FakeMonitor()

    def rule(self, scene_only):
        return kickoff.KickoffRule(
            {"start": {"x_m": -5.0, "y_m": 0.0}, "kickoff": {"at_start_radius_m": 0.3, "settle_s": 1.0}},
            scene_only, agent_started_s=100.0,
                                   clock=lambda: self.now)

    def test_ground_truth_a_server_second_at_the_start_pose(self):
        rule = self.rule(scene_only=False)
        self.assertFalse(rule.due(self.mon))
        self.mon.sample = (3.0, {"torso": [-4.0, 0.0, 0.35]})  # not there yet
        self.assertFalse(rule.due(self.mon))
        self.mon.sample = (3.5, {"torso": [-5.1, 0.1, 0.35]})
        self.assertFalse(rule.due(self.mon))
        self.mon.sample = (4.48, {"torso": [-5.1, 0.1, 0.35]})
        self.assertFalse(rule.due(self.mon))
        self.now += 1000.0  # wall time does not count with ground truth
        self.assertFalse(rule.due(self.mon))
        self.mon.sample = (4.5, {"torso": [-5.1, 0.1, 0.35]})
        self.assertTrue(rule.due(self.mon))

    def test_scene_graph_samples_or_wall_time_at_the_start_pose(self):
        rule = self.rule(scene_only=True)
        self.mon.scene_pose = (0.0, 0, -5.0, 0.0, 0.35, 0.0, 2.0)
        self.mon.messages = kickoff.SETTLE_SCENE_SAMPLES
        self.assertFalse(rule.due(self.mon))  # first seen at the start: the count starts
        self.mon.scene_samples = [None] * (kickoff.SETTLE_SCENE_SAMPLES - 1)
        self.assertFalse(rule.due(self.mon))
        self.mon.scene_samples.append(None)
        self.assertTrue(rule.due(self.mon))
        rule = self.rule(scene_only=True)
        self.mon.scene_samples = []
        self.assertFalse(rule.due(self.mon))
        self.now += kickoff.SCENE_SETTLE_WALL_S
        self.assertTrue(rule.due(self.mon))

    def test_scene_graph_never_at_the_start_kicks_off_after_the_wait(self):
        rule = self.rule(scene_only=True)
        self.mon.messages = 1000
        self.now += kickoff.KICKOFF_ANYWAY_S
        self.assertFalse(rule.due(self.mon))
        self.now += 0.01
        self.assertTrue(rule.due(self.mon))
        self.assertFalse(self.rule(scene_only=False).due(self.mon))  # not without --server


if __name__ == "__main__":
    unittest.main()
