#!/usr/bin/python3
"""The referee harness without a server: scenario files and their errors, percepts and
hinge commands, monitor messages (game state, fouls, positions) and their cycles,
trace comparison and its tolerances, the per-half counts, an unreachable server,
and the catalogue (every scenario has a stock recording made from its current file,
every expected failure names a scenario and a part)."""
import copy
import json
import os
import socket
import sys
import tempfile
import threading
import unittest

sys.path.insert(0, os.path.dirname(os.path.abspath(__file__)))

from referee_scenarios_test import (ALL_PARTS, DATA, STREAMS, counts_of,  # noqa: E402
                                    expected_failures)
from rc3d.referee.agents import Percept, hinge_commands  # noqa: E402
from rc3d.referee.counts import count_lines, follow  # noqa: E402
from rc3d.referee.monitor_log import (FOUL_TYPES, MessageReader, MonitorError,  # noqa: E402
                                     assign_cycles)
from rc3d.referee.scenario import ScenarioError, bundled_names, load, validate  # noqa: E402
from rc3d.referee.session import Session, SessionError  # noqa: E402
from rc3d.referee.trace import PARTS, compare, foul_episodes  # noqa: E402
from rc3d.wire import frame  # noqa: E402

MINIMAL = {"description": "d", "cycles": 10,
           "agents": [{"name": "L2", "team": "A", "unum": 2}],
           "timeline": [{"cycle": 0, "trainer": ["(playMode PlayOn)"]}]}
PERCEPT = ("(time (now 104.62))(GS (unum 2) (team left) (sl 1) (sr 0) (t 12.34) (pm PlayOn))"
           "(GYR (n torso) (rt 0.00 0.00 0.00))(HJ (n hj1) (ax -0.00))(HJ (n llj3) (ax 10.50))")
# A stock-shaped full state: the ball, a robot with its team (the torso mesh under a
# rotation-only offset transform) and a robot before its init.
FULL = ("((time 1.5)(team_left A)(half 1)(score_left 1)(score_right 0)(play_mode 3)"
        "(pass_mode_score_wait_left 5.5)(foul 3 6 1 2))(RSG 0 1)("
        "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 2 3 0.042 1)(nd StaticMesh (load "
        "models/soccerball.obj) (sSc 0.042 0.042 0.042)))"
        "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 0 1)(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 "
        "-5 1 0.38 1)(nd TRF (SLT -1 0 0 0 0 -1 0 0 0 0 1 0 0 0 0 1)(nd StaticMesh (load "
        "models/naobody0.obj) (sSc 0.1 0.1 0.1)(resetMaterials matNum2 matLeft matType0)))))"
        "(nd TRF (SLT 1 0 0 0 0 1 0 0 0 0 1 0 0 0 10 1)(nd StaticMesh (load "
        "models/naobody0.obj) (resetMaterials matNum matTeam))))")
UPDATE = ("((time 1.54))(RDS 0 1)((nd (SLT 1 0 0 0 0 1 0 0 0 0 1 0 2.5 3 0.042 1)(nd))"
          "(nd(nd(nd(nd))))(nd(nd)))")


class ScenarioFiles(unittest.TestCase):
    def check_error(self, change, *words):
        data = copy.deepcopy(MINIMAL)
        change(data)
        with self.assertRaises(ScenarioError) as e:
            validate(data, "x.yaml")
        for w in words:
            self.assertIn(w, str(e.exception))

    def test_every_bundled_scenario_loads(self):
        names = bundled_names()
        self.assertGreaterEqual(len(names), 20)
        for name in names:
            self.assertEqual(load(name)["name"], name)

    def test_defaults_are_filled_in(self):
        data = validate(copy.deepcopy(MINIMAL), "x.yaml")
        self.assertEqual(data["agents"][0]["type"], 0)
        self.assertEqual(data["samples"], [0, 60])

    def test_bad_files_are_refused_with_place_and_reason(self):
        self.check_error(lambda d: d.update(cycels=5), "x.yaml", "unknown key 'cycels'")
        self.check_error(lambda d: d["agents"][0].update(tem="A"), "agents[0]", "'tem'")
        self.check_error(lambda d: d["agents"][0].pop("unum"), "missing key 'unum'")
        self.check_error(lambda d: d["agents"][0].update(type=5), "robot type 0-4")
        self.check_error(lambda d: d["agents"][0].update(beam=[1, 2]), "beam must be")
        self.check_error(lambda d: d["agents"].append(dict(d["agents"][0])), "used twice")
        self.check_error(lambda d: d["timeline"][0].update(cycle=3), "odd", "timeline[0]")
        self.check_error(lambda d: d["timeline"][0].update(cycle=10), "not before the end")
        self.check_error(lambda d: d["timeline"][0].update(trainer=["(ball (pos 1 2)"]),
                         "not an S-expression")
        self.check_error(lambda d: d["timeline"].append(
            {"cycle": 1, "agent": "X", "commands": ["(pass)"]}), "must name one of")
        self.check_error(lambda d: d["timeline"].append(
            {"cycle": 1, "agent": "L2", "joints": {"knee": 3}}), "not a hinge perceptor")
        self.check_error(lambda d: d.update(cycles="10"), "'cycles' must be a int")

    def test_a_missing_file_names_the_bundled_ones(self):
        with self.assertRaises(ScenarioError) as e:
            load("no_such_scenario")
        self.assertIn("kickoff_touch", str(e.exception))


class Agents(unittest.TestCase):
    def test_percept_fields(self):
        p = Percept(PERCEPT)
        self.assertEqual((p.now, p.t, p.pm, p.sl, p.sr, p.unum, p.team),
                         (104.62, 12.34, "PlayOn", 1, 0, 2, "left"))
        self.assertEqual(p.joints_deg, {"hj1": -0.0, "llj3": 10.5})

    def test_hinge_commands_drive_toward_the_target_within_the_speed_limit(self):
        cmds = hinge_commands({"llj3": 20.5, "hj1": -90.0, "laj1": 0.0},
                              {"hj1": -0.0, "llj3": 10.5})
        self.assertEqual(cmds[0], "(he1 -6.0000)")  # clamped
        self.assertTrue(cmds[1].startswith("(lle3 1.39"))  # 8/s * 10 deg
        self.assertEqual(len(cmds), 2)  # no angle known for laj1


class Monitor(unittest.TestCase):
    def test_state_fouls_and_positions_from_the_scene_graph(self):
        reader = MessageReader()
        e = reader.feed(FULL)
        self.assertEqual((e["time"], e["half"], e["score_left"], e["play_mode"], e["team_left"]),
                         (1.5, 1, 1, 3, "A"))
        self.assertEqual(e["pass_wait"], "left")
        self.assertEqual(e["fouls"], [{"index": 3, "type": "Charging", "side": "left",
                                       "unum": 2}])
        self.assertEqual(e["robots"], {"left 2": [-5.0, 1.0, 0.38]})
        self.assertEqual(e["ball"], [2.0, 3.0, 0.042])
        e = reader.feed(UPDATE)
        self.assertEqual((e["time"], e["score_left"], e["fouls"], e["pass_wait"]),
                         (1.54, 1, [], None))
        self.assertEqual(e["ball"], [2.5, 3.0, 0.042])

    def test_without_the_scene_only_the_game_state(self):
        e = MessageReader(scene=False).feed(FULL)
        self.assertEqual(e["play_mode"], 3)
        self.assertNotIn("robots", e)

    def test_messages_are_placed_every_second_cycle_from_their_anchors(self):
        gs = {c: 0.0 for c in range(-5, 1)}
        gs.update({c: 0.02 * c for c in range(1, 10)})
        entries = [{"time": t} for t in (0.0, 0.0, 0.0, 0.02, 0.06, 0.1)]
        self.assertEqual(assign_cycles(entries, gs), [None, -3, -1, 1, 3, 5])

    def test_unplaceable_or_inconsistent_streams_are_errors(self):
        with self.assertRaises(MonitorError):
            assign_cycles([{"time": 0.0}] * 3, {0: 0.0, 1: 0.0})
        gs = {c: 0.02 * c for c in range(1, 10)}
        with self.assertRaises(MonitorError):
            assign_cycles([{"time": 0.02}, {"time": 0.04}], gs)


class Traces(unittest.TestCase):
    TRACE = {"init": {"L2": {"unum": 2, "side": "left"}},
             "gs": {"L2": [{"cycle": 0, "t": 0.02, "pm": "KickOff_Left", "sl": 0, "sr": 0}]},
             "monitor": [{"cycle": 1, "time": 0.04, "play_mode": "KickOff_Left", "half": 1,
                          "score": [0, 0], "pass_wait": None}],
             "teams": ["A", None], "fouls": [],
             "positions": [{"at": 0, "after": 0, "monitor_cycle": 1, "ball": [0, 0, 0.042],
                            "robots": {"left 2": [-1.0, 0.5, 0.38]}}]}

    def diffs(self, change):
        got = copy.deepcopy(self.TRACE)
        change(got)
        return compare(self.TRACE, got)

    def test_same_trace_no_difference(self):
        self.assertEqual(self.diffs(lambda t: None), {p: [] for p in PARTS})

    def test_exact_and_tolerant_quantities(self):
        d = self.diffs(lambda t: t["gs"]["L2"][0].update(t=0.024, cycle=1))
        self.assertEqual(d["gs"], [("gs.L2[0].cycle", 0, 1)])  # t within 0.005 s
        d = self.diffs(lambda t: t["positions"][0]["robots"]["left 2"].__setitem__(0, -0.95))
        self.assertEqual(len(d["positions"]), 1)
        d = self.diffs(lambda t: t["positions"][0]["robots"]["left 2"].__setitem__(0, -0.98))
        self.assertEqual(d["positions"], [])
        d = self.diffs(lambda t: t["positions"][0].update(monitor_cycle=2))
        self.assertEqual(d["positions"], [])  # not compared

    def test_missing_items_and_lengths(self):
        d = self.diffs(lambda t: t["fouls"].append({"cycle": 5, "type": "Touching"}))
        self.assertEqual(d["monitor"], [("fouls[0] (lengths 0, 1)", "<missing>",
                                         {"cycle": 5, "type": "Touching"})])
        d = self.diffs(lambda t: t["init"].update(L2=None))
        self.assertEqual(d["gs"], [("init.L2", {"unum": 2, "side": "left"}, None)])
        d = self.diffs(lambda t: t["positions"][0]["robots"].pop("left 2"))
        self.assertEqual(d["positions"][0][2], "<missing>")

    def test_a_held_foul_is_one_episode(self):
        # In the order of the monitor messages, as the trace has them.
        fouls = [{"type": "Incapable", "side": "left", "unum": 2, "cycle": c}
                 for c in (100, 101, 103)] + [
            {"type": "Touching", "side": "left", "unum": 4, "cycle": 103},
            {"type": "Incapable", "side": "left", "unum": 2, "cycle": 125}]
        self.assertEqual(foul_episodes(fouls), [100, 103, 125])


class Counts(unittest.TestCase):
    LINES = ["((time 0)(half 1)(score_left 0)(score_right 0)(play_mode 0))(RSG 0 1)()",
             "((time 0.02)(play_mode 1))", "((time 1)(play_mode 3))",
             "((time 5)(play_mode 5))", "((time 21)(play_mode 3))",
             "((time 30)(score_left 1)(play_mode 13))", "((time 33)(play_mode 2))",
             "((time 34)(play_mode 3)(foul 1 4 2 5))", "((time 34.02)(foul 2 4 2 5))",
             "((time 40)(foul 3 1 1 3))", "((time 45)(play_mode 6))", "((time 47)(play_mode 3))",
             "", "((time 300.01)(half 2)(play_mode 0))", "((time 300.03)(play_mode 2))",
             "((time 301)(play_mode 3))", "((time 302)(play_mode 8))", "not a message"]

    def test_counts_per_half(self):
        halves = count_lines(self.LINES).halves
        first = {k: v for k, v in halves["1"].items() if v}
        self.assertEqual(first, {"goals_left": 1, "kick_in_right": 1, "drop_ball": 1,
                                 "corner_left": 1, "foul_Incapable_right": 1,
                                 "foul_Touching_left": 1})
        self.assertEqual({k: v for k, v in halves["2"].items() if v}, {"goal_kick_left": 1})


class CountsOfStockStreams(unittest.TestCase):
    """The stock server's monitor streams of some scenarios (game state only), counted:
    what each scenario made the stock referee do, per half."""
    EXPECTED = {
        "charging": {"1": {"foul_Charging_left": 1}},  # 26 records, one held foul
        "free_kick_repulsion": {"1": {"free_kick_left": 1, "drop_ball": 1}},  # 14.98 s
        "goal_line_left_by_left": {"1": {"corner_right": 1}},
        "goal_line_left_by_right": {"1": {"goal_kick_left": 1}},
        "goal_right": {"1": {"goals_left": 1}},  # the kick-off after it is no set piece
        "half_time_game_over": {"1": {}, "2": {}},
        "illegal_defence": {"1": {"foul_IllegalDefence_left": 1}},
        "kickin_repulsion": {"1": {"kick_in_right": 1, "drop_ball": 1}},
        "not_standing": {"1": {"foul_Incapable_left": 1}},
        "pass_mode": {"1": {"pass_mode_left": 1, "goal_kick_right": 1}},
        "touching_group": {"1": {"foul_Touching_left": 1}},
    }

    def test_each_stored_stream_gives_what_its_scenario_made_the_referee_do(self):
        stored = sorted(f[:-4] for f in os.listdir(STREAMS) if f.endswith(".log"))
        self.assertEqual(stored, sorted(self.EXPECTED))
        for name in stored:
            self.assertEqual(counts_of(os.path.join(STREAMS, name + ".log")),
                             self.EXPECTED[name], name)

    def test_a_log_of_every_10th_cycle_counts_the_same(self):
        # The stock sparkmonitor.log: a message every 10th cycle, with what changed
        # since its last one (the logger's own game-state and foul items) -- here
        # the whole state and every foul since. The drop ball's 15 s and a held
        # foul's run are then judged with that period.
        for name in ("charging", "free_kick_repulsion", "kickin_repulsion", "not_standing"):
            with open(os.path.join(STREAMS, name + ".log")) as f:
                sparse = every_10th_cycle(f.readlines())
            halves = count_lines(sparse).halves
            self.assertEqual({h: {k: v for k, v in c.items() if v} for h, c in halves.items()},
                             self.EXPECTED[name], name)


    def test_following_a_monitor_port_counts_and_saves_what_it_reads(self):
        # A fake monitor port sends a stored stream in bursts of frames, then closes.
        with open(os.path.join(STREAMS, "kickin_repulsion.log")) as f:
            lines = [line.rstrip("\n") for line in f]
        with socket.socket() as server, tempfile.TemporaryDirectory() as d:
            server.bind(("127.0.0.1", 0))
            server.listen(1)

            def serve():
                conn, _ = server.accept()
                with conn:
                    for i in range(0, len(lines), 50):
                        conn.sendall(b"".join(frame(t) for t in lines[i:i + 50]))

            sender = threading.Thread(target=serve)
            sender.start()
            saved = os.path.join(d, "saved.log")
            counts = follow("127.0.0.1", server.getsockname()[1], saved)
            sender.join()
            with open(saved) as f:
                self.assertEqual([line.rstrip("\n") for line in f], lines)
        self.assertEqual({h: {k: v for k, v in c.items() if v} for h, c in counts.halves.items()},
                         self.EXPECTED["kickin_repulsion"])


def every_10th_cycle(lines):
    """Monitor lines (one every 2nd cycle) -> one line every 10th cycle, each with the
    whole game state and the fouls reported since the line before."""
    reader, fouls, out = MessageReader(scene=False), [], []
    for i, line in enumerate(lines):
        entry = reader.feed(line.strip())
        fouls += [f"(foul {f['index']} {FOUL_TYPES.index(f['type'])} "
                  f"{1 if f['side'] == 'left' else 2} {f['unum']})" for f in entry["fouls"]]
        if i % 5 == 0 and entry["time"] is not None:
            state = "".join(f"({k} {entry[k]})" for k in
                            ("half", "score_left", "score_right", "play_mode") if k in entry)
            out.append(f"((time {entry['time']}){state}{''.join(fouls)})")
            fouls = []
    return out


class Servers(unittest.TestCase):
    def test_an_unreachable_server_is_a_clear_error(self):
        with socket.socket() as s:
            s.bind(("127.0.0.1", 0))
            port = s.getsockname()[1]
        scn = validate(copy.deepcopy(MINIMAL), "x.yaml")
        scn["name"] = "x"
        with self.assertRaises(SessionError) as e:
            Session(scn, "127.0.0.1", port, port).run()
        self.assertIn(f"cannot connect to 127.0.0.1:{port}", str(e.exception))


class Catalogue(unittest.TestCase):
    def test_every_scenario_has_a_stock_recording_of_its_current_file(self):
        recorded = sorted(f[:-5] for f in os.listdir(DATA) if f.endswith(".json"))
        self.assertEqual(recorded, bundled_names())
        for name in recorded:
            with open(os.path.join(DATA, name + ".json")) as f:
                trace = json.load(f)
            scn = load(name)
            self.assertEqual(trace["server"], "rcssserver3d 0.7.3", name)
            self.assertEqual((trace["scenario"], trace["cycles"], trace["samples"]),
                             (name, scn["cycles"], scn["samples"]), name)
            self.assertEqual(trace["setup"], {"agents": scn["agents"],
                                              "timeline": scn["timeline"]},
                             f"{name}: the scenario changed since it was recorded")

    def test_expected_failures_name_scenarios_and_parts(self):
        names = set(bundled_names())
        for (name, part), reason in expected_failures().items():
            self.assertIn(name, names, f"expected failure of an unknown scenario {name}")
            self.assertIn(part, ALL_PARTS, f"{name}: unknown part {part}")
            self.assertTrue(reason)

    def test_a_malformed_list_line_is_an_error(self):
        with tempfile.TemporaryDirectory() as d:
            path = os.path.join(d, "list.txt")
            with open(path, "w") as f:
                f.write("# comment\nkickoff_touch monitor\n")
            with self.assertRaises(ValueError):
                expected_failures(path)


if __name__ == "__main__":
    unittest.main()
