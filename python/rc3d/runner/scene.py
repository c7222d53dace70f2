"""The monitor's scene graph (protocol.md §10.3) -> one robot's torso pose.

For servers without simserver-lite's rc3dGT stream (a real rcssserver3d): the
full state `(RSG 0 1)` gives the tree, each `(RDS 0 1)` update the changed
transforms in the same node order. The robot is the branch whose `naobody`
mesh carries the materials matLeft|matRight and matNum<unum> (as RoboViz finds
it); its pose is the product of the transforms above that mesh.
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


class SceneTracker:
    """Feed every monitor message; `torso()` gives (x, y, z, yaw) of the robot."""

    def __init__(self, team="left", unum=1):
        self.team_material = "matLeft" if team.lower() == "left" else "matRight"
        self.num_material = f"matNum{unum}"
        self.root = None
        self.path = None  # nodes from the scene root to the torso mesh
        self.game_time_s = None
        self.play_mode = None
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
        for pred in items[0]:
            if isinstance(pred, list) and len(pred) == 2 and pred[0] == "time":
                self.game_time_s = float(pred[1])
            if isinstance(pred, list) and len(pred) == 2 and pred[0] == "play_mode":
                self.play_mode = int(pred[1])
        kind = items[1]
        tree = items[2]
        if kind[:1] == ["RSG"]:
            self.root = _build(["nd", ""] + tree)
            self.path = self._find(self.root, [])
            self.full_states += 1
        elif kind[:1] == ["RDS"] and self.root is not None:
            if not _update(self.root, ["nd"] + tree):
                self.errors += 1
        return True

    def _find(self, node, path):
        path = path + [node]
        if node.mesh and "naobody" in node.mesh and self.team_material in node.materials \
                and self.num_material in node.materials:
            return path
        for child in node.children:
            found = self._find(child, path)
            if found:
                return found
        return None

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
        if not self.path:
            return None
        nodes = self.path[:-1]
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
        # Column 1 is the torso's +y (forward) axis in the field frame, column 2 its up.
        return m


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
