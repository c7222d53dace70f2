"""What the match harness learns from the monitor port, kept as one game record.

Two inputs, in arrival order:
- the game predicates that open every monitor message (protocol.md §10.2: time, half,
  team names, score, play mode, fouls), read from the message's first list only (the
  scene graph behind it is not parsed: the positions come from the second input);
- simserver-lite's rc3dGT ground truth (every robot's torso and feet, the ball, every
  cycle), from which come each player's distance walked and falls, the ball track,
  the final positions and the players near the ball (the scorer of a goal).

A server without rc3dGT (the stock rcssserver3d) gives the positions through its
scene graph instead (`apply_scene`: torsos and the ball, no feet).
"""

import math
import re

from rc3d.runner.falls import FALL_TORSO_Z_M, GET_UP_MARGIN_M
from rc3d.runner.geometry import torso_angles
from rc3d.runner.scene import parse_sexp

SIDES = ("left", "right")
# The foul types of the monitor's (foul <index> <type> <team> <unum>) predicate.
FOUL_TYPES = ("crowding", "touching", "illegal_defence", "illegal_attack", "incapable",
              "kick_off", "charging", "self_collision")
# A foot within this of the ball centre (horizontal, m) counts as a touch: the ball's
# radius and half a foot length with a margin. The monitor stream names no toucher.
TOUCH_RADIUS_M = 0.2
# The same from the scene graph, which gives the torso only: the feet reach about
# 0.15 m ahead of the torso centre.
SCENE_TOUCH_RADIUS_M = 0.3
# A torso that moves more than this between two samples was placed (beam, referee,
# trainer), not walked: the NAO walks below 1 m/s, 0.02 m a cycle.
TELEPORT_STEP_M = 0.25
BALL_TRACK_PERIOD_S = 0.2  # one ball sample per this much game time
# Play modes in which the game clock stands (protocol.md §9.1).
CLOCK_STOPPED = ("BeforeKickOff", "GameOver")
_MATERIALS = re.compile(r"\(resetMaterials ([^)]*)\)")


def predicate_list(msg):
    """(the first list of a monitor message parsed as a list of predicates, the index
    just after it), or (None, 0) when the message does not open with one. Only that
    prefix is read."""
    if not msg.startswith("("):
        return None, 0
    depth = 0
    for i, c in enumerate(msg):
        if c == "(":
            depth += 1
        elif c == ")":
            depth -= 1
            if depth == 0:
                try:
                    return parse_sexp(msg[:i + 1])[0], i + 1
                except (ValueError, IndexError):
                    return None, 0
    return None, 0


def scene_robots(msg):
    """{(side, unum)} of the robots in a full state's scene graph: every mesh whose
    materials name a team (matLeft/matRight) and a number (matNum<n>), as RoboViz
    finds robots (protocol.md §10.3)."""
    robots = set()
    for m in _MATERIALS.finditer(msg):
        names = m.group(1).split()
        side = "left" if "matLeft" in names else "right" if "matRight" in names else None
        nums = [n[6:] for n in names if n.startswith("matNum") and n[6:].isdigit()]
        if side and nums:
            robots.add((side, int(nums[0])))
    return robots


class PlayerStats:
    """One robot's distance walked (m), falls and last pose, while the clock runs."""

    def __init__(self):
        self.distance_m = 0.0
        self.falls = []  # game times (s) of each fall
        self.down = False
        self.last_xy = None
        self.pose = None  # (x, y, z, yaw) of the last sample in play
        self.pending = None  # the latest sample, until a monitor message says play went on

    def add(self, game_t, x, y, z, yaw, counting):
        """One sample of the torso centre (m, field frame) and heading (rad)."""
        if counting and self.last_xy is not None:
            step = math.hypot(x - self.last_xy[0], y - self.last_xy[1])
            if step < TELEPORT_STEP_M:
                self.distance_m += step
        self.last_xy = (x, y)
        # rc3dGT comes every cycle, the play mode every monitor message (every second
        # cycle): a sample may show the beam of a half time or a goal whose play mode
        # has not arrived yet. So it becomes the last pose in play only when the next
        # monitor message still says play (commit_pose).
        if counting:
            self.pending = (x, y, z, yaw)
        if self.pose is None:
            self.pose = (x, y, z, yaw)
        if not self.down and z < FALL_TORSO_Z_M:
            self.down = True
            if counting:
                self.falls.append(game_t)
        elif self.down and z > FALL_TORSO_Z_M + GET_UP_MARGIN_M:
            self.down = False

    def commit_pose(self, in_play):
        """A monitor message came: the pending sample was in play if it says so."""
        if in_play and self.pending is not None:
            self.pose = self.pending
        self.pending = None


class GameRecord:
    """The game so far. `apply_message` takes every monitor message; `apply_gt` takes
    parsed rc3dGT samples. Not thread-safe: the caller holds a lock."""

    def __init__(self):
        self.play_modes = []  # names in index order, from the full state's header
        self.time_s = None
        self.half = 1
        self.teams = {"left": "", "right": ""}
        self.score = {"left": 0, "right": 0}
        self.play_mode = None  # name
        self.messages = 0
        self.gt_messages = 0
        self.sim_time_s = None  # rc3dGT time (runs in BeforeKickOff too)
        self.events = []  # play-mode changes
        self.goals = []
        self.fouls = []
        self._foul_indices = set()
        self.players = {}  # (side, unum) -> PlayerStats
        self.ball = None  # (x, y)
        self.present = set()  # (side, unum) of the robots in the last rc3dGT sample
        self.scene = set()  # (side, unum) of the robots in the last full state
        self.ball_track = []  # (half, game t, x, y)
        self.last_touch = None  # {"side", "unum", "time_s", "half"}
        self._baseline = False  # the first message sets the score without goals

    # --- monitor messages -------------------------------------------------------
    def apply_message(self, msg):
        preds, end = predicate_list(msg)
        if preds is None:
            return
        self.messages += 1
        if msg[end:end + 8].lstrip().startswith("(RSG"):
            self.scene = scene_robots(msg)
        values, fouls = {}, []
        for p in preds:
            if not isinstance(p, list) or len(p) < 2 or not isinstance(p[0], str):
                continue
            if p[0] == "play_modes":
                self.play_modes = [v for v in p[1:] if isinstance(v, str)]
            elif p[0] == "foul":
                fouls.append(p[1:])
            elif isinstance(p[1], str):
                values[p[0]] = p[1]
        self._apply_values(values)
        for f in fouls:  # at this message's time
            self._foul(f)
        in_play = self.play_mode is not None and self.play_mode not in CLOCK_STOPPED and \
            not self.play_mode.startswith("Goal")
        for p in self.players.values():
            p.commit_pose(in_play)

    def _apply_values(self, v):
        try:
            if "time" in v:
                self.time_s = float(v["time"])
            if "half" in v:
                self.half = int(v["half"])
            for side in SIDES:
                if f"team_{side}" in v:
                    self.teams[side] = v[f"team_{side}"]
            new_score = {s: int(v.get(f"score_{s}", self.score[s])) for s in SIDES}
            mode = self._mode_name(v["play_mode"]) if "play_mode" in v else self.play_mode
        except ValueError:
            return  # a garbled predicate: keep the last good state
        if not self._baseline:
            self.score, self._baseline = new_score, True
        for side in SIDES:
            for _ in range(max(0, new_score[side] - self.score[side])):
                self._goal(side)
        self.score = new_score
        if mode != self.play_mode:
            self.play_mode = mode
            self.events.append({"half": self.half, "time_s": self.time_s, "play_mode": mode,
                                "score": dict(self.score)})

    def _mode_name(self, index):
        i = int(index)
        return self.play_modes[i] if 0 <= i < len(self.play_modes) else f"play_mode_{i}"

    def _foul(self, args):
        try:
            index, kind, team, unum = (int(a) for a in args[:4])
        except (ValueError, TypeError):
            return
        if index in self._foul_indices:
            return
        self._foul_indices.add(index)
        self.fouls.append({"index": index, "half": self.half, "time_s": self.time_s,
                           "type": FOUL_TYPES[kind] if 0 <= kind < len(FOUL_TYPES) else kind,
                           "side": {1: "left", 2: "right"}.get(team, team), "unum": unum})

    def _goal(self, side):
        scorer = self._scorer(side)
        goal = {"side": side, "team": self.teams[side], "half": self.half,
                "time_s": self.time_s, "time_in_half_s": self.time_in_half(),
                "scorer": scorer}
        if scorer and scorer["method"] == "last_touch" and scorer["side"] != side:
            goal["own_goal"] = True
        self.goals.append(goal)

    def _scorer(self, side):
        """The last player whose foot was at the ball in this half, else the scoring
        side's player nearest to the ball (a guess: nobody was seen at it)."""
        if self.last_touch is not None and self.last_touch["half"] == self.half:
            return {"side": self.last_touch["side"], "unum": self.last_touch["unum"],
                    "method": "last_touch", "touch_time_s": self.last_touch["time_s"]}
        candidates = [(k, p) for k, p in self.players.items() if p.pose and k[0] == side]
        if self.ball is None or not candidates:
            return None
        (_, unum), _ = min(candidates, key=lambda kp: math.hypot(kp[1].pose[0] - self.ball[0],
                                                                 kp[1].pose[1] - self.ball[1]))
        return {"side": side, "unum": unum, "method": "nearest"}

    def time_in_half(self):
        """Game time since the start of this half (halves start at 0 and 300 s)."""
        if self.time_s is None:
            return None
        return self.time_s - (300.0 if self.half == 2 else 0.0)

    # --- ground truth -----------------------------------------------------------
    def apply_gt(self, t, agents, ball):
        """One rc3dGT sample: (sim time, {(team, unum): agent dict}, ball (x, y))."""
        self.gt_messages += 1
        self.sim_time_s = t
        self.present = {k for k in agents if k[0] in SIDES}
        samples = [(team, unum, (*a["torso"], torso_angles(a["q"])[0]),
                    ball is not None and self._at_ball(a, ball))
                   for (team, unum), a in agents.items()]
        self._players_sample(samples, ball)

    def apply_scene(self, robots, ball):
        """The scene graph's robots (rc3d.runner.scene.RobotPose) and ball (x, y, z),
        for a server without rc3dGT: no feet there, so a torso within
        SCENE_TOUCH_RADIUS_M of the ball counts as a touch."""
        ball_xy = None if ball is None else (ball[0], ball[1])
        samples = [(r.team, r.unum, (r.x, r.y, r.z, r.yaw), ball_xy is not None and
                    math.hypot(r.x - ball_xy[0], r.y - ball_xy[1]) < SCENE_TOUCH_RADIUS_M)
                   for r in robots]
        self._players_sample(samples, ball_xy)

    def _players_sample(self, samples, ball):
        """samples: (team, unum, (x, y, z, yaw), at the ball) of every robot."""
        counting = self.play_mode is not None and self.play_mode not in CLOCK_STOPPED
        for team, unum, pose, at_ball in samples:
            if team not in SIDES:
                continue
            self.players.setdefault((team, unum), PlayerStats()).add(self.time_s, *pose,
                                                                     counting)
            if counting and at_ball:
                self.last_touch = {"side": team, "unum": unum, "time_s": self.time_s,
                                   "half": self.half}
        if ball is not None:
            self._ball_sample(ball)

    @staticmethod
    def _at_ball(a, ball):
        return any(math.hypot(f[0] - ball[0], f[1] - ball[1]) < TOUCH_RADIUS_M
                   for f in (a["lfoot"], a["rfoot"]))

    def _ball_sample(self, ball):
        if self.play_mode is not None and self.play_mode.startswith("Goal"):
            self.last_touch = None  # the next goal needs a touch of its own
        self.ball = ball
        if self.time_s is None or self.play_mode in CLOCK_STOPPED:
            return
        last = self.ball_track[-1] if self.ball_track else None
        if last is None or last[0] != self.half or \
                self.time_s - last[1] >= BALL_TRACK_PERIOD_S - 1e-9:
            self.ball_track.append((self.half, self.time_s, ball[0], ball[1]))

    def on_field(self, side):
        """How many robots of a side the last rc3dGT sample showed (without rc3dGT:
        the last full state of the scene graph)."""
        return sum(1 for (s, _) in (self.present if self.gt_messages else self.scene)
                   if s == side)
