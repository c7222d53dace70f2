"""The match harness's game record (rc3d.match.game) on literal monitor messages: a
real stock full state (tests/data/rcssserver3d/monitor.txt), then scripted updates
and rc3dGT samples for goals and scorers, fouls, falls and distance.

    game_test.py SOURCE_DIR
"""

import os
import sys

from rc3d.match.game import GameRecord, predicate_list, scene_robots
from rc3d.runner.ground_truth import parse_gt, parse_gt_ball
from rc3d.runner.scene import RobotPose


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def gt(t, ball, *agents):
    """An rc3dGT message: agents (team, unum, (x, y, z), foot (x, y))."""
    parts = [f"(rc3dGT (t {t:.6f})"]
    for team, unum, (x, y, z), (fx, fy) in agents:
        parts.append(f" (agent (team {team}) (unum {unum}) (torso {x} {y} {z} 1 0 0 0)"
                     f" (com {x} {y} {z}) (lfoot {fx} {fy} 0.02 0 1) (rfoot {fx} {fy} 0.02 0 1))")
    parts.append(f" (ball {ball[0]} {ball[1]} 0.042))")
    return "".join(parts)


def feed_gt(rec, msg):
    t, agents = parse_gt(msg)
    rec.apply_gt(t, agents, parse_gt_ball(msg))


def test_stock_full_state(source_dir):
    path = os.path.join(source_dir, "tests", "data", "rcssserver3d", "monitor.txt")
    with open(path) as f:
        lines = [line.strip() for line in f]
    full = [line for line in lines if predicate_list(line)[1] and
            line[predicate_list(line)[1]:].startswith("(RSG")]
    # On connect, then as the robot appears and inits: its team materials come last.
    check(len(full) == 4, f"{len(full)} full states")
    preds, _ = predicate_list(full[0])
    check(any(p[0] == "play_modes" and len(p) == 22 for p in preds), "21 play modes")
    check(scene_robots(full[0]) == set(), "no team materials before the init")
    check(scene_robots(full[-1]) == {("left", 1)}, scene_robots(full[-1]))
    rec = GameRecord()
    for line in lines:
        rec.apply_message(line)
    check(rec.play_mode == "BeforeKickOff" and rec.teams["left"] == "RefTest", rec.teams)
    check(rec.on_field("left") == 1 and rec.on_field("right") == 0, rec.scene)
    check(predicate_list("(RDS 0 1") == (None, 0), "an unbalanced message is none")


def test_goals_fouls_falls():
    rec = GameRecord()
    header = "((play_modes BeforeKickOff KickOff_Left KickOff_Right PlayOn)(time 0)(half 1)" \
             "(score_left 2)(score_right 0)(play_mode 0))(RSG 0 1)()"
    rec.apply_message(header)
    check(rec.goals == [] and rec.score["left"] == 2, "the first message is the baseline")
    rec.apply_message("((time 0.02)(play_mode 3))(RDS 0 1)()")
    # Left 3's foot at the ball, right 5 far away; then the ball rolls on alone.
    feed_gt(rec, gt(1.0, (5.0, 1.0), ("left", 3, (4.9, 1.0, 0.35), (5.05, 1.0)),
                    ("right", 5, (9.0, 0.0, 0.35), (9.0, 0.0))))
    feed_gt(rec, gt(1.02, (6.0, 1.0), ("left", 3, (4.9, 1.0, 0.35), (4.9, 1.0)),
                    ("right", 5, (9.0, 0.0, 0.35), (9.0, 0.0))))
    rec.apply_message("((time 10.5)(score_left 3)(play_mode 13))(RDS 0 1)()")
    check(len(rec.goals) == 1, rec.goals)
    g = rec.goals[0]
    check(g["side"] == "left" and g["time_s"] == 10.5 and g["half"] == 1, g)
    check(g["scorer"]["side"] == "left" and g["scorer"]["unum"] == 3 and
          g["scorer"]["method"] == "last_touch" and "own_goal" not in g, g)
    check(rec.events[-1]["play_mode"] == "play_mode_13", "an index past the header's list")
    # A foul record is reported once even when the predicate repeats.
    rec.apply_message("((time 12)(foul 4 2 2 5))(RDS 0 1)()")
    rec.apply_message("((time 12.04)(foul 4 2 2 5))(RDS 0 1)()")
    check(rec.fouls == [{"index": 4, "half": 1, "time_s": 12.0, "type": "illegal_defence",
                         "side": "right", "unum": 5}], rec.fouls)
    rec.apply_message("((time x)(score_left 9))(RDS 0 1)()")
    check(rec.score["left"] == 3 and rec.time_s == 12.04, "a garbled message changes nothing")


def test_distance_and_falls():
    rec = GameRecord()
    rec.apply_message("((play_modes BeforeKickOff KickOff_Left KickOff_Right PlayOn)"
                      "(time 0)(play_mode 3))(RSG 0 1)()")
    track = [(0.0, 0.35), (0.01, 0.35), (0.02, 0.2), (0.02, 0.27), (0.02, 0.22),
             (0.02, 0.36), (3.02, 0.36), (3.03, 0.36)]  # one fall; a 3 m placement
    for i, (x, z) in enumerate(track):
        rec.time_s = 0.02 * i
        feed_gt(rec, gt(0.02 * i, (0, 0), ("right", 2, (x, 0.0, z), (x, 5.0))))
    p = rec.players[("right", 2)]
    check(len(p.falls) == 1, p.falls)
    check(abs(p.distance_m - 0.03) < 1e-9, p.distance_m)
    check(rec.on_field("right") == 1 and rec.last_touch is None, rec.last_touch)


def test_final_pose_is_the_last_in_play():
    """A sample that shows the half-time beam before its monitor message (rc3dGT
    every cycle, the play mode every second one) is not the final pose."""
    rec = GameRecord()
    rec.apply_message("((play_modes BeforeKickOff KickOff_Left KickOff_Right PlayOn)"
                      "(time 299.96)(half 1)(play_mode 3))(RSG 0 1)()")
    feed_gt(rec, gt(299.98, (5, 0), ("left", 7, (6.0, 2.0, 0.35), (6.1, 2.0))))
    rec.apply_message("((time 300.0)(play_mode 3))(RDS 0 1)()")
    feed_gt(rec, gt(300.02, (5, 0), ("left", 7, (-3.5, -3.5, 0.35), (-3.4, -3.5))))  # beamed
    rec.apply_message("((time 300.0)(half 2)(play_mode 0))(RDS 0 1)()")
    feed_gt(rec, gt(300.04, (0, 0), ("left", 7, (-3.5, -3.5, 0.35), (-3.4, -3.5))))
    pose = rec.players[("left", 7)].pose
    check(pose[:2] == (6.0, 2.0), f"final pose {pose}: the beam, not the last pose in play")


def test_scene_positions():
    """A server without rc3dGT: the scene graph's torsos; one within 0.3 m of the ball
    is its toucher, and a fall counts from the torso height alone."""
    rec = GameRecord()
    rec.apply_message("((play_modes BeforeKickOff KickOff_Left KickOff_Right PlayOn)"
                      "(time 0)(play_mode 3))(RSG 0 1)()")
    near = RobotPose("right", 4, 2, 1.25, 0.0, 0.35, 3.1, 0.0)
    far = RobotPose("left", 9, 4, -3.0, 0.0, 0.35, 0.0, 0.0)
    rec.apply_scene([near, far], (1.0, 0.0, 0.042))
    rec.apply_scene([near._replace(x=1.35, z=0.1), far], (2.0, 0.0, 0.042))
    check(rec.last_touch["side"] == "right" and rec.last_touch["unum"] == 4, rec.last_touch)
    check(len(rec.players[("right", 4)].falls) == 1, "a fall from the torso height")
    check(abs(rec.players[("right", 4)].distance_m - 0.1) < 1e-9, "distance")
    check(rec.ball_track[-1][2:] == (1.0, 0.0) and rec.gt_messages == 0, rec.ball_track)


def main():
    test_stock_full_state(sys.argv[1])
    test_goals_fouls_falls()
    test_distance_and_falls()
    test_final_pose_is_the_last_in_play()
    test_scene_positions()
    print("game record: OK")


if __name__ == "__main__":
    main()
