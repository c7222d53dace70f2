"""./run match and ./run tournament against simserver-lite with scripted stand-in
teams (rc3d.match.standin: players that init, beam and answer (syn), and whose
trainer puts the ball into a goal, pushes a player over or kills the server at a
game time). No stock server, no UT agent.

    match_test.py BUILD_DIR match|server-dies|interrupted|tournament
"""

import csv
import json
import os
import subprocess
import sys
import tempfile

from rc3d.paths import python_env

PY = sys.executable


def standin(*actions):
    """A stand-in team's command template."""
    return (f"{PY} -m rc3d.match.standin --port {{port}} --mport {{mport}} --team {{team}} "
            f"--players {{players}} {' '.join(actions)}").strip()


def run(module, build, *args):
    proc = subprocess.run([PY, "-m", module, "--build", build, *args], capture_output=True,
                          text=True, env=python_env(), timeout=600)
    print(proc.stdout)
    print(proc.stderr, file=sys.stderr)
    return proc


def left_behind(score):
    """Processes still running the team commands of a match (score.json's)."""
    out = subprocess.run(["ps", "-eo", "args"], capture_output=True, text=True).stdout
    return [line for line in out.splitlines()
            if any(line.strip() == cmd for cmd in score["commands"].values())]


def load(folder, name):
    with open(os.path.join(folder, name)) as f:
        return json.load(f) if name.endswith(".json") else list(csv.DictReader(f))


def check(cond, what):
    if not cond:
        raise AssertionError(what)


def test_match(build, tmp):
    """Two 8 s halves: left scores at 3 s and knocks its player 1 over at 1 s, right
    scores at 302 s (4 s into the second half); the harness ends each half."""
    proc = run("rc3d.match", build, "--left", standin("--goal-at 3 --push-at 1"),
               "--right", standin("--goal-at 302"), "--players", "2",
               "--half-time", "8", "--results", tmp, "--id", "m", "--no-video")
    check(proc.returncode == 0, f"exit {proc.returncode}")
    folder = os.path.join(tmp, "m")
    s = load(folder, "score.json")
    check(s["ended"] == "game over", s["ended"])
    check(s["score"] == {"left": 1, "right": 1}, s["score"])
    check(s["goals_by_half"] == {"1": {"left": 1, "right": 0}, "2": {"left": 0, "right": 1}},
          s["goals_by_half"])
    g1, g2 = s["goals"]
    check(g1["side"] == "left" and g1["half"] == 1 and 3.0 <= g1["time_s"] < 4.0, g1)
    check(g2["side"] == "right" and g2["half"] == 2 and 2.0 <= g2["time_in_half_s"] < 3.0 + 1,
          g2)
    # Nobody was at the ball (the trainer threw it): the scorer is the scoring side's
    # nearest player, and no own goal is claimed.
    check(g1["scorer"]["side"] == "left" and g1["scorer"]["method"] == "nearest"
          and "own_goal" not in g1, g1)
    modes = [(e["half"], e["play_mode"]) for e in load(folder, "events.json")["play_modes"]]
    expected = [(1, "BeforeKickOff"), (1, "KickOff_Left"), (1, "PlayOn"), (1, "Goal_Left"),
                (1, "KickOff_Right"), (2, "BeforeKickOff"), (2, "KickOff_Right"),
                (2, "PlayOn"), (2, "Goal_Right"), (2, "KickOff_Left"), (2, "GameOver")]
    check(modes == expected, f"play modes {modes}")
    players = {(r["side"], int(r["unum"])): r for r in load(folder, "players.csv")}
    check(sorted(players) == [("left", 1), ("left", 2), ("right", 1), ("right", 2)],
          sorted(players))
    check(int(players[("left", 1)]["falls"]) == 1, players[("left", 1)])
    check(all(int(r["falls"]) == 0 for k, r in players.items() if k != ("left", 1)), players)
    check(float(players[("left", 1)]["distance_m"]) > 0.2, players[("left", 1)])
    check(float(players[("right", 1)]["final_x_m"]) > 0 > float(players[("left", 1)]["final_x_m"]),
          "each side stands in its own half")
    check(os.path.getsize(os.path.join(folder, "summary.png")) > 10000, "summary.png")
    check(len(load(folder, "ball_track.csv")) > 50, "ball track")
    check(not left_behind(s), f"left behind: {left_behind(s)}")


def test_server_dies(build, tmp):
    """The server is killed (trainer killsim) at 4 s, after a goal at 2 s: exit 3, a
    clear message, the results so far, nothing left running. The server runs with two
    physics threads, which the harness passes on."""
    proc = run("rc3d.match", build, "--left", standin("--goal-at 2 --killsim-at 4"),
               "--right", standin(), "--players", "1", "--half-time", "30",
               "--physics-threads", "2", "--results", tmp, "--id", "d", "--no-video")
    check(proc.returncode == 3, f"exit {proc.returncode}")
    check("server went away" in proc.stderr, proc.stderr)
    s = load(os.path.join(tmp, "d"), "score.json")
    check(s["ended"] == "server went away", s["ended"])
    check("--physics-threads 2" in s["server"], s["server"])
    check(s["score"] == {"left": 1, "right": 0} and len(s["goals"]) == 1, s["score"])
    check(4.0 <= s["last_game_time_s"] < 6.0, s["last_game_time_s"])
    check(os.path.exists(os.path.join(tmp, "d", "summary.png")), "summary.png")
    check(not left_behind(s), f"left behind: {left_behind(s)}")


def test_interrupted(build, tmp):
    """SIGTERM to a running match: the teams and the server stopped, the results so
    far written (ended "interrupted")."""
    cmd = [PY, "-m", "rc3d.match", "--build", build, "--left", standin("--goal-at 1"),
           "--right", standin(), "--players", "1", "--half-time", "300", "--results", tmp,
           "--id", "i", "--no-video"]
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, text=True, env=python_env())
    for line in proc.stdout:  # the harness tells the goal as it sees it
        if line.strip().startswith("goal left"):
            break
    proc.terminate()
    proc.wait(timeout=60)
    check(proc.returncode == 1, f"exit {proc.returncode}")
    s = load(os.path.join(tmp, "i"), "score.json")
    check(s["ended"] == "interrupted", s["ended"])
    check(s["score"]["left"] == 1, s["score"])
    check(not left_behind(s), f"left behind: {left_behind(s)}")


def test_tournament(build, tmp):
    """Two one-half games on two Dask workers; ours scores once a game, on the right
    side in the second game (--alternate-sides)."""
    proc = run("rc3d.match.tournament", build, "--games", "2", "--workers", "2",
               "--left", standin("--goal-at 2"), "--opponent", standin(),
               "--alternate-sides", "--players", "1", "--halves", "1", "--half-time", "5",
               "--results", tmp, "--id", "t")
    check(proc.returncode == 0, f"exit {proc.returncode}")
    folder = os.path.join(tmp, "t")
    s = load(folder, "summary.json")
    check((s["wins"], s["draws"], s["losses"]) == (2, 0, 0), s)
    check((s["goals_for"], s["goals_against"]) == (2, 0), s)
    check(s["goal_difference_mean"] == 1.0 and s["goal_difference_se"] == 0.0, s)
    check(s["halves"] == 2 and s["goal_difference_per_half_mean"] == 1.0, s)
    rows = load(folder, "games.csv")
    check([r["our_side"] for r in rows] == ["left", "right"], rows)
    for r in rows:
        score = load(r["folder"], "score.json")
        check(score["ended"] == "half over", score["ended"])
        check(score["goals"][0]["side"] == r["our_side"], score["goals"])
        check(not left_behind(score), f"left behind: {left_behind(score)}")


def main():
    build, which = sys.argv[1], sys.argv[2]
    test = {"match": test_match, "server-dies": test_server_dies,
            "interrupted": test_interrupted, "tournament": test_tournament}[which]
    with tempfile.TemporaryDirectory(prefix="rc3d-match-test-") as tmp:
        test(build, tmp)
    print(f"{which}: OK")


if __name__ == "__main__":
    main()
