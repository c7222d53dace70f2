"""The monitor stream (protocol.md §10): the game predicates and the scene graph ->
the game state, the ball and every robot's torso pose.

The one reader of monitor messages on the Python side, for a live monitor port and
for game logs (the stock sparkmonitor.log: one message per line) alike. The full
state `(RSG 0 1)` gives the tree, each `(RDS 0 1)` update the changed transforms in
the same node order. A robot is the branch whose `naobody` mesh carries the
materials matLeft|matRight and matNum<unum> (as RoboViz finds it); its pose is the
product of the transforms above that mesh. The ball is the transform above the mesh
whose name ends with soccerball.obj.
"""

import math
import re
from collections import namedtuple

PLAY_ON = 3  # monitor play_mode index of PlayOn (protocol.md §9.1)
# The play modes in index order (protocol.md §9.1), for a stream whose header has
# not come yet; a full state's play_modes list replaces them.
PLAY_MODES = (
    "BeforeKickOff", "KickOff_Left", "KickOff_Right", "PlayOn", "KickIn_Left",
    "KickIn_Right", "corner_kick_left", "corner_kick_right", "goal_kick_left",
    "goal_kick_right", "offside_left", "offside_right", "GameOver", "Goal_Left",
    "Goal_Right", "free_kick_left", "free_kick_right", "direct_free_kick_left",
    "direct_free_kick_right", "pass_left", "pass_right")
_TOKEN = re.compile(r"\(|\)|[^\s()]+")


def parse_sexp(text):
    """Top-level lists of an s-expression string, as nested Python lists of str."""
    stack, out = [], []
    for tok in _TOKEN.findall(text):
        if tok == "(":
            stack.append([])
        elif tok == ")":
            if not stack:
                raise ValueError("unbalanced ')'")
            done = stack.pop()
            (stack[-1] if stack else out).append(done)
        else:
            if not stack:
                raise ValueError(f"atom {tok!r} outside a list")
            stack[-1].append(tok)
    if stack:
        raise ValueError("unbalanced '('")
    return out


class Node:
    __slots__ = ("kind", "slt", "children", "mesh", "materials")

    def __init__(self, kind):
        self.kind = kind
        self.slt = None
        self.children = []
        self.mesh = None
        self.materials = []


def _build(lst):
    kind = lst[1] if len(lst) > 1 and isinstance(lst[1], str) else ""
    node = Node(kind)
    for item in lst[1:]:
        if not isinstance(item, list) or not item:
            continue
        head = item[0]
        if head == "nd":
            node.children.append(_build(item))
        elif head == "SLT":
            node.slt = [float(v) for v in item[1:17]]
        elif head == "load" and len(item) > 1:
            node.mesh = item[1]
        elif head == "resetMaterials":
            node.materials = item[1:]
    return node


def _update(node, lst):
    kids = [item for item in lst[1:] if isinstance(item, list) and item and item[0] == "nd"]
    for item in lst[1:]:
        if isinstance(item, list) and item and item[0] == "SLT":
            node.slt = [float(v) for v in item[1:17]]
    for child, item in zip(node.children, kids):
        _update(child, item)
    return len(kids) == len(node.children)


def _mul(a, b):
    """Column-major 4x4 product a*b."""
    out = [0.0] * 16
    for c in range(4):
        for r in range(4):
            out[c * 4 + r] = sum(a[k * 4 + r] * b[c * 4 + k] for k in range(4))
    return out


IDENTITY = [1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0, 0, 0, 0, 0, 1.0]


def parse_message(msg):
    """A monitor message -> (predicates, kind "RSG"|"RDS", scene list); ValueError
    saying why when it is not one (protocol.md §10.2: three lists)."""
    items = parse_sexp(msg)
    if len(items) < 3 or not isinstance(items[1], list) or items[1][:1] not in (["RSG"], ["RDS"]):
        raise ValueError("not a monitor message: expected "
                         "'(<predicates>)(RSG 0 1)(<scene>)' or '(...)(RDS 0 1)(...)'")
    return items[0], items[1][0], items[2]


class GameState:
    """The game predicates of the stream so far (protocol.md §10.2). Rule constants
    (FieldLength, ...) are in `constants`, floats."""

    def __init__(self):
        self.constants = {}
        self.play_modes = list(PLAY_MODES)
        self.time_s = None
        self.team_left = ""
        self.team_right = ""
        self.half = 1
        self.score_left = 0
        self.score_right = 0
        self.play_mode = None  # index into play_modes

    def apply(self, predicates):
        for pred in predicates:
            if not isinstance(pred, list) or len(pred) < 2 or not isinstance(pred[0], str):
                continue
            name, value = pred[0], pred[1]
            if name == "play_modes":
                self.play_modes = [v for v in pred[1:] if isinstance(v, str)]
            elif not isinstance(value, str):
                continue
            elif name == "time":
                self.time_s = float(value)
            elif name in ("team_left", "team_right"):
                setattr(self, name, value)
            elif name in ("half", "score_left", "score_right", "play_mode"):
                setattr(self, name, int(value))
            elif len(pred) == 2 and name[:1].isupper():
                try:
                    self.constants[name] = float(value)
                except ValueError:
                    pass

    def play_mode_name(self):
        """The play mode's name, as the stream's header spells it ("" before any)."""
        if self.play_mode is None:
            return ""
        if 0 <= self.play_mode < len(self.play_modes):
            return self.play_modes[self.play_mode]
        return f"play mode {self.play_mode}"


# A robot as the scene graph shows it: team "left"|"right", unum, robot type (the
# digit of its naobody<type>.obj mesh), torso centre (m, field frame), yaw (rad, of the
# torso's forward axis) and tilt (deg, of its up axis from the vertical).
RobotPose = namedtuple("RobotPose", "team unum type x y z yaw tilt_deg")


def _robot_of(node):
    """(team, unum, type) if `node` is a NAO torso mesh with its team materials."""
    if not node.mesh or "naobody" not in node.mesh:
        return None
    team = "left" if "matLeft" in node.materials else \
        "right" if "matRight" in node.materials else None
    nums = [m[6:] for m in node.materials if m.startswith("matNum") and m[6:].isdigit()]
    if team is None or not nums:
        return None
    digits = "".join(c for c in node.mesh.rsplit("naobody", 1)[1] if c.isdigit())
    return team, int(nums[0]), int(digits) if digits else 0


def _torso_matrix(path):
    """The torso body's field-frame transform (column-major 4x4) from the nodes above
    its mesh (the path ends with the mesh)."""
    nodes = path[:-1]
    # The real tree puts the mesh under a rotation-only offset transform: the
    # torso body is the transform above it (simserver-lite has no such offset).
    last = nodes[-1] if nodes else None
    if last is not None and last.slt and len(last.children) == 1 and \
            max(abs(v) for v in last.slt[12:15]) < 1e-6:
        nodes = nodes[:-1]
    m = IDENTITY
    for node in nodes:
        if node.slt:
            m = _mul(m, node.slt)
    return m


def _pose(key, m):
    team, unum, kind = key
    # Column 1 is the torso's +y (forward) axis in the field frame, column 2 its up.
    return RobotPose(team, unum, kind, m[12], m[13], m[14], math.atan2(m[5], m[4]),
                     math.degrees(math.acos(max(-1.0, min(1.0, m[10])))))


class MonitorView:
    """What a monitor would show after the messages fed so far: `game` (GameState),
    `ball()` and `robots()`. `feed` raises ValueError for a message that is not a
    monitor message; an update that does not follow the full state's tree counts in
    `mismatches` (its matching part is applied)."""

    def __init__(self):
        self.game = GameState()
        self.root = None
        self.full_states = 0  # (RSG 0 1) messages seen: a fresh tree each
        self.updates_before_full = 0  # RDS messages with no tree to apply them to
        self.mismatches = 0
        self._ball_path = None
        self._robot_paths = {}  # (team, unum, type) -> nodes from the root to the mesh

    def feed(self, msg):
        predicates, kind, tree = parse_message(msg)
        if kind == "RSG":
            self.root = _build(["nd", ""] + tree)
            self._ball_path = None
            self._robot_paths = {}
            self._index(self.root, [])
            self.full_states += 1
        elif self.root is None:
            self.updates_before_full += 1
        elif not _update(self.root, ["nd"] + tree):
            self.mismatches += 1
        self.game.apply(predicates)

    def _index(self, node, path):
        path = path + [node]
        if node.mesh and node.mesh.endswith("soccerball.obj") and self._ball_path is None:
            self._ball_path = path
        key = _robot_of(node)
        if key is not None and key not in self._robot_paths:
            self._robot_paths[key] = path
        for child in node.children:
            self._index(child, path)

    def ball(self):
        """(x, y, z) of the ball centre in the field frame (m), or None."""
        if not self._ball_path:
            return None
        m = IDENTITY
        for node in self._ball_path[:-1]:
            if node.slt:
                m = _mul(m, node.slt)
        return m[12], m[13], m[14]

    def robots(self):
        """Every robot with its team materials, as RobotPose, left team first, by unum."""
        return [_pose(key, _torso_matrix(path))
                for key, path in sorted(self._robot_paths.items(),
                                        key=lambda kv: (kv[0][0] != "left", kv[0][1]))]

    def robot(self, team, unum):
        """One robot's RobotPose, or None."""
        for key, path in self._robot_paths.items():
            if key[0] == team and key[1] == unum:
                return _pose(key, _torso_matrix(path))
        return None

    def robot_path(self, team, unum):
        """Nodes from the scene root to one robot's torso mesh, or None."""
        for key, path in self._robot_paths.items():
            if key[:2] == (team, unum):
                return path
        return None


class SceneTracker:
    """Feed every monitor message; `torso()` gives (x, y, z, yaw) of one robot."""

    def __init__(self, team="left", unum=1):
        self.team = "left" if team.lower() == "left" else "right"
        self.unum = unum
        self.view = MonitorView()
        self.parse_errors = 0

    @property
    def errors(self):
        """Messages that did not parse, and updates that did not follow the tree."""
        return self.parse_errors + self.view.mismatches

    @property
    def full_states(self):
        return self.view.full_states

    @property
    def game_time_s(self):
        return self.view.game.time_s

    @property
    def play_mode(self):
        return self.view.game.play_mode

    @property
    def path(self):
        """Nodes from the scene root to the robot's torso mesh, or None."""
        return self.view.robot_path(self.team, self.unum)

    def feed(self, msg):
        try:
            self.view.feed(msg)
        except ValueError:
            self.parse_errors += 1
            return False
        return True

    def torso(self):
        """(x, y, z, yaw) of the torso mesh in the field frame, or None."""
        pose = self.torso_with_tilt()
        return None if pose is None else pose[:4]

    def torso_tilt_deg(self):
        """Angle between the torso's up axis and the field's, degrees, or None."""
        pose = self.torso_with_tilt()
        return None if pose is None else pose[4]

    def torso_with_tilt(self):
        """(x, y, z, yaw, tilt deg) from one walk down the tree, or None."""
        pose = self.view.robot(self.team, self.unum)
        return None if pose is None else (pose.x, pose.y, pose.z, pose.yaw, pose.tilt_deg)


def scene_track(samples):
    """Scene-graph samples [(game time, play mode, x, y, z, yaw, tilt deg)] -> rows
    with t_s = game time since PlayOn (the game clock starts at the kick-off; the
    first PlayOn sample marks t = 0)."""
    on = [s for s in samples if s[1] == PLAY_ON]
    if not on:
        return []
    t0 = on[0][0]
    rows, seen = [], set()
    for gt, mode, x, y, z, yaw, *tilt in samples:
        if gt < t0 or gt in seen:
            continue  # BeforeKickOff (clock frozen) or a repeated time stamp
        seen.add(gt)
        row = {"t_s": gt - t0, "torso_x_m": x, "torso_y_m": y, "torso_z_m": z, "yaw_rad": yaw}
        if tilt and tilt[0] is not None:
            row["tilt_deg"] = tilt[0]
        rows.append(row)
    return rows
