"""The monitor's scene graph (protocol.md §10.3) -> torso poses and the ball.

For servers without simserver-lite's rc3dGT stream (a real rcssserver3d): the
full state `(RSG 0 1)` gives the tree, each `(RDS 0 1)` update the changed
transforms in the same node order. A robot is the branch whose `naobody`
mesh carries the materials matLeft|matRight and matNum<unum> (as RoboViz finds
it); its pose is the product of the transforms above that mesh. The ball is the
mesh `models/soccerball.obj`. The first list of every message (the game
predicates: time, play mode, score, ...) is kept as parsed.
"""

import math
import re

PLAY_ON = 3  # monitor play_mode index of PlayOn (protocol.md §9.1)
MONITOR_LAG_S = 0.02  # a trainer command shows in the monitor one cycle later (§10.1)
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


def _is_torso_mesh(node):
    return bool(node.mesh) and "naobody" in node.mesh


def _robot_key(node):
    """(side, unum) of a torso mesh from its materials, or None before its init."""
    side = "left" if "matLeft" in node.materials else (
        "right" if "matRight" in node.materials else None)
    nums = [m[6:] for m in node.materials if m.startswith("matNum") and m[6:].isdigit()]
    return (side, int(nums[0])) if side and nums else None


def _find_all(node, path, wanted, out):
    """Every path from the root to a mesh for which wanted(node) holds."""
    path = path + [node]
    if wanted(node):
        out.append(path)
    for child in node.children:
        _find_all(child, path, wanted, out)
    return out


def _product(nodes):
    m = IDENTITY
    for node in nodes:
        if node.slt:
            m = _mul(m, node.slt)
    return m


def torso_matrix(path):
    """The field-frame transform (column-major 4x4) of the torso body whose mesh
    ends `path`."""
    nodes = path[:-1]
    # The real tree puts the mesh under a rotation-only offset transform: the
    # torso body is the transform above it (simserver-lite has no such offset).
    last = nodes[-1] if nodes else None
    if last is not None and last.slt and len(last.children) == 1 and \
            max(abs(v) for v in last.slt[12:15]) < 1e-6:
        nodes = nodes[:-1]
    # Column 1 is the torso's +y (forward) axis in the field frame, column 2 its up.
    return _product(nodes)


class SceneTracker:
    """Feed every monitor message; `torso()` gives (x, y, z, yaw) of the robot,
    `robot_positions()` every robot's torso centre, `ball_position()` the ball."""

    def __init__(self, team="left", unum=1):
        self.team_material = "matLeft" if team.lower() == "left" else "matRight"
        self.num_material = f"matNum{unum}"
        self.root = None
        self.path = None  # nodes from the scene root to the torso mesh
        self._robot_paths = None  # {(side, unum): path}, found once per full state
        self._ball_path = None
        self.game_time_s = None
        self.play_mode = None
        self.predicates = []  # the last message's first list, parsed
        self.errors = 0
        self.full_states = 0  # (RSG 0 1) messages seen: a fresh tree each

    def feed(self, msg):
        try:
            items = parse_sexp(msg)
        except ValueError:
            self.errors += 1
            return False
        if len(items) < 3:
            return False
        self.predicates = items[0]
        for pred in items[0]:
            if isinstance(pred, list) and len(pred) == 2 and pred[0] == "time":
                self.game_time_s = float(pred[1])
            if isinstance(pred, list) and len(pred) == 2 and pred[0] == "play_mode":
                self.play_mode = int(pred[1])
        kind = items[1]
        tree = items[2]
        if kind[:1] == ["RSG"]:
            self.root = _build(["nd", ""] + tree)
            mine = _find_all(self.root, [], lambda n: _is_torso_mesh(n) and
                             self.team_material in n.materials and
                             self.num_material in n.materials, [])
            self.path = mine[0] if mine else None
            self._robot_paths = self._ball_path = None
            self.full_states += 1
        elif kind[:1] == ["RDS"] and self.root is not None:
            if not _update(self.root, ["nd"] + tree):
                self.errors += 1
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
        m = self._torso_matrix()
        if m is None:
            return None
        return (m[12], m[13], m[14], math.atan2(m[5], m[4]),
                math.degrees(math.acos(max(-1.0, min(1.0, m[10])))))

    def _torso_matrix(self):
        """The torso body's field-frame transform (column-major 4x4), or None."""
        return torso_matrix(self.path) if self.path else None

    def robot_positions(self):
        """{(side, unum): (x, y, z)} of every initialised robot's torso centre in the
        field frame; robots without a team (before or after a refused init) are not
        in it. {} before the first full state."""
        if self.root is None:
            return {}
        if self._robot_paths is None:
            self._robot_paths = {}
            for path in _find_all(self.root, [], _is_torso_mesh, []):
                key = _robot_key(path[-1])
                if key:
                    self._robot_paths[key] = path
        return {key: tuple(torso_matrix(path)[12:15])
                for key, path in self._robot_paths.items()}

    def ball_position(self):
        """(x, y, z) of the ball's centre in the field frame, or None."""
        if self.root is None:
            return None
        if self._ball_path is None:
            found = _find_all(self.root, [], lambda n: bool(n.mesh) and
                              n.mesh.endswith("soccerball.obj"), [])
            self._ball_path = found[0] if found else []
        return tuple(_product(self._ball_path[:-1])[12:15]) if self._ball_path else None


def scene_track(samples):
    """Scene-graph samples [(game time, play mode, x, y, z, yaw, tilt deg)] -> rows
    with t_s = game time since PlayOn (the game clock starts at the kick-off). The
    first PlayOn sample is the monitor message written at the end of the cycle after
    the one that read the kick-off (stock MonitorControl, and simserver-lite as it),
    so t = 0 is one cycle (0.02 s) before it: the kick-off cycle, as the agent's."""
    on = [s for s in samples if s[1] == PLAY_ON]
    if not on:
        return []
    t0 = on[0][0] - MONITOR_LAG_S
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
