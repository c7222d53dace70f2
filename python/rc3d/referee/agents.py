"""The scripted agents of a referee scenario: one TCP connection each, the percept
fields the harness needs (server time, GS, hinge angles), and each reply.

An agent's own messages are counted from 1. Its script is fixed so that nothing
depends on timing: the stock server does not wait for an agent in its first 5
percept cycles, so those get `(syn)` only; `init` answers message INIT_MESSAGE, the
beam (own-team frame, as the protocol has it) follows once GS has announced the
unum, and hinge targets, when given, are held from then on by a proportional
velocity command on each named hinge. Every reply ends with `(syn)`.
"""
import math
import re

from rc3d.referee.connection import FramedConnection

INIT_MESSAGE = 8  # after the 5 cycles the stock server does not wait for
BEAM_MESSAGE = INIT_MESSAGE + 3  # GS announces the init in message INIT_MESSAGE + 2
NEXT_AGENT_MESSAGE = BEAM_MESSAGE + 1  # the next agent connects after this one
JOINT_GAIN_PER_S = 8.0  # hinge speed per angle error, rad/s per rad
MAX_JOINT_SPEED_RADPS = 6.0
SCENE = "(scene rsg/agent/nao/nao_hetero.rsg {type})"

_NOW = re.compile(r"\(time \(now ([-+\d.eE]+)\)\)")
_GS_ITEM = re.compile(r"\((unum|team|sl|sr|t|pm) ([^()\s]+)\)")
_HJ = re.compile(r"\(HJ \(n (\w+)\) \(ax ([-+\d.eE]+)\)\)")


class AgentError(Exception):
    """A connection or a message that the harness cannot go on with."""


def balanced_list(text, head):
    """The balanced list that starts with `head` in text, or None."""
    start = text.find(head)
    if start < 0:
        return None
    depth = 0
    for i in range(start, len(text)):
        depth += {"(": 1, ")": -1}.get(text[i], 0)
        if depth == 0:
            return text[start:i + 1]
    return None


class Percept:
    """What the harness reads from one server message."""

    __slots__ = ("now", "t", "pm", "sl", "sr", "unum", "team", "joints_deg")

    def __init__(self, text):
        now = _NOW.search(text)
        gs = balanced_list(text, "(GS ")
        if not now or gs is None:
            raise AgentError(f"a server message without (time (now ..)) or GS: {text[:120]!r}")
        items = dict(_GS_ITEM.findall(gs))
        self.now = float(now.group(1))
        self.t = float(items.get("t", "nan"))
        self.pm = items.get("pm")
        self.sl = int(items.get("sl", 0))
        self.sr = int(items.get("sr", 0))
        self.unum = int(items["unum"]) if "unum" in items else None
        self.team = items.get("team")
        self.joints_deg = {n: float(v) for n, v in _HJ.findall(text)}


def hinge_commands(targets_deg, joints_deg):
    """`(<effector> <rad/s>)` for each target hinge (perceptor name, e.g. llj3 ->
    effector lle3), driving it toward its target angle."""
    out = []
    for name, target in sorted(targets_deg.items()):
        if name not in joints_deg:
            continue
        v = JOINT_GAIN_PER_S * math.radians(target - joints_deg[name])
        v = max(-MAX_JOINT_SPEED_RADPS, min(MAX_JOINT_SPEED_RADPS, v))
        effector = name[:-2] + "e" + name[-1] if name[-2] == "j" else name
        out.append(f"({effector} {v:.4f})")
    return out


class ScriptedAgent(FramedConnection):
    """One agent of a scenario (its `spec` from the scenario file)."""

    def __init__(self, spec, host, port):
        super().__init__(host, port, f"agent {spec['name']}", AgentError)
        self.spec = spec
        self.name = spec["name"]
        self.inbox = []  # percepts read but not yet taken by the session
        self.count = 0  # messages taken so far (the last one's own number)
        self.announced = None  # (unum, side) once GS has announced the init
        self.beamed = False
        self.in_step = False  # gets its percept in the same cycle as the pacer
        self.targets_deg = dict(spec.get("joints", {}))
        self.send_frames([SCENE.format(type=spec["type"]) + "(syn)"])

    def fill(self):
        """Reads what has arrived into the inbox."""
        self.inbox += [Percept(text) for text in self.read_frames()]

    def take(self):
        """The next percept (the inbox must not be empty); updates the announcement."""
        p = self.inbox.pop(0)
        self.count += 1
        if p.unum is not None and p.team is not None:
            self.announced = (p.unum, p.team)
        return p

    def reply(self, percept, extra=(), joints=None):
        """Answers the percept just taken: the script's command for this message,
        `extra` (the scenario's commands), hinge velocities, then (syn)."""
        if joints:
            self.targets_deg.update(joints)
        parts = []
        if self.count == INIT_MESSAGE:
            parts.append(f"(init (unum {self.spec['unum']})(teamname {self.spec['team']}))")
        beam = self.spec.get("beam")
        if beam and not self.beamed and self.count >= BEAM_MESSAGE and self.announced:
            parts.append("(beam {:g} {:g} {:g})".format(*beam))
            self.beamed = True
        parts += list(extra)
        if self.targets_deg and self.count >= BEAM_MESSAGE:
            parts += hinge_commands(self.targets_deg, percept.joints_deg)
        self.send_frames(["".join(parts) + "(syn)"])
