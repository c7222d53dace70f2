"""The monitor port as the referee harness reads it: trainer commands out; every
message in, reduced to the game state it shows (time, half, score, play mode, team
names, the fouls it reports) and where the ball and every robot are, read from the
scene graph by runner.scene.MonitorView.

Which cycle a monitor message shows is not told by the message, and the stock
server's monitor socket delivers in bursts (Nagle), so arrival order against the
agents' percepts says nothing. `assign_cycles` places the messages by content: a
message whose game time matches the GS time of exactly one cycle anchors there, and
the messages, one every 2nd cycle, follow from the anchors.
"""
from collections import defaultdict

from rc3d.referee.agents import balanced_list
from rc3d.referee.connection import FramedConnection
from rc3d.runner.scene import MonitorView, parse_message, parse_sexp

PLAY_MODES = ("BeforeKickOff KickOff_Left KickOff_Right PlayOn KickIn_Left KickIn_Right "
              "corner_kick_left corner_kick_right goal_kick_left goal_kick_right offside_left "
              "offside_right GameOver Goal_Left Goal_Right free_kick_left free_kick_right "
              "direct_free_kick_left direct_free_kick_right pass_left pass_right").split()
FOUL_TYPES = ("Crowding Touching IllegalDefence IllegalAttack Incapable KickOff Charging "
              "SelfCollision").split()
FOUL_SIDES = {"1": "left", "2": "right"}
MONITOR_PERIOD_CYCLES = 2
# Sent in every message while that team may not score after its pass mode.
PASS_WAIT_KEYS = {"pass_mode_score_wait_left": "left", "pass_mode_score_wait_right": "right"}
STATE_KEYS = ("half", "score_left", "score_right", "play_mode", "team_left", "team_right")


class MonitorError(Exception):
    """A monitor connection or stream that the harness cannot use."""


def log_line(text):
    """A monitor message as one line of a monitor log (what rc3d.referee.counts reads)."""
    return text.replace("\n", " ") + "\n"


def play_mode_name(index):
    return PLAY_MODES[index] if 0 <= index < len(PLAY_MODES) else f"unknown({index})"


def foul_of(pred):
    """(foul index type team unum) -> dict, or None if malformed."""
    if len(pred) != 5 or not all(isinstance(v, str) for v in pred[1:]):
        return None
    try:
        index, kind, unum = int(pred[1]), int(pred[2]), int(pred[4])
    except ValueError:
        return None
    return {"index": index, "type": FOUL_TYPES[kind] if 0 <= kind < len(FOUL_TYPES) else kind,
            "side": FOUL_SIDES.get(pred[3], pred[3]), "unum": unum}


class MessageReader:
    """Turns monitor messages, in order, into entries: the game state so far (values
    persist until a message changes them), the fouls and the pass-mode wait of this
    message, and (with scene=True) the ball's and every robot's position."""

    def __init__(self, scene=True):
        self.view = MonitorView() if scene else None
        self.state = {}
        self.entries = []

    def _predicates(self, text):
        """The message's first list (the game predicates), parsed; None if broken."""
        if self.view is not None:
            try:
                self.view.feed(text)
            except ValueError:
                return None
            return parse_message(text)[0]
        first = balanced_list(text, "(")
        try:
            return parse_sexp(first)[0] if first else None
        except ValueError:
            return None

    def feed(self, text):
        preds = self._predicates(text)
        if preds is None:
            return None
        entry = {"time": None, "fouls": [], "pass_wait": None}
        for pred in preds:
            if not isinstance(pred, list) or len(pred) < 2:
                continue
            key = pred[0]
            if key == "foul":
                foul = foul_of(pred)
                if foul:
                    entry["fouls"].append(foul)
            elif key in PASS_WAIT_KEYS:
                entry["pass_wait"] = PASS_WAIT_KEYS[key]
            elif key == "time" and len(pred) == 2:
                entry["time"] = float(pred[1])
            elif key in STATE_KEYS and len(pred) == 2:
                value = pred[1]
                self.state[key] = value if key.startswith("team") else int(value)
        entry.update(self.state)
        if self.view is not None:
            entry["robots"] = {f"{r.team} {r.unum}": [round(v, 4) for v in (r.x, r.y, r.z)]
                               for r in self.view.robots()}
            ball = self.view.ball()
            entry["ball"] = [round(v, 4) for v in ball] if ball else None
        self.entries.append(entry)
        return entry


class MonitorLog(MessageReader):
    """A monitor connection: `send` trainer commands, `fill` reads what arrived (kept
    as received in `messages`)."""

    def __init__(self, host, port):
        super().__init__()
        self.connection = FramedConnection(host, port, "the monitor port", MonitorError)
        self.messages = []

    def fileno(self):
        return self.connection.fileno()

    def send(self, commands):
        if commands:
            self.connection.send_frames(commands)

    def fill(self):
        for text in self.connection.read_frames():
            self.messages.append(text)
            self.feed(text)

    def close(self):
        self.connection.close()


def assign_cycles(entries, gs_time_by_cycle):
    """The cycle each monitor entry shows -> list (None before the stream's anchors
    reach). gs_time_by_cycle: {cycle: GS game time}; anchors are entries whose game
    time matches exactly one cycle's. MonitorError when there is no anchor or when
    anchors disagree (a lost or extra message)."""
    cycles_of_time = defaultdict(list)
    for cycle, t in gs_time_by_cycle.items():
        cycles_of_time[round(t, 2)].append(cycle)
    anchors = []
    for i, entry in enumerate(entries):
        if entry["time"] is None:
            continue
        found = cycles_of_time.get(round(entry["time"], 2), [])
        if len(found) == 1:
            anchors.append((i, found[0]))
    if not anchors:
        raise MonitorError("no monitor message could be placed in a cycle: the game clock "
                           "never ran (a scenario needs a kick-off or PlayOn somewhere)")
    offsets = {cycle - MONITOR_PERIOD_CYCLES * i for i, cycle in anchors}
    if len(offsets) != 1:
        raise MonitorError("the monitor messages are not one every 2nd cycle: anchors "
                           f"(message, cycle) {anchors[:3]} ... {anchors[-3:]}")
    offset = offsets.pop()
    first = anchors[0][0]
    # Before the first anchor only what follows it is sure: the connect-time full
    # state of the stream's first message is not an output cycle's.
    return [None if i < first and i == 0 else offset + MONITOR_PERIOD_CYCLES * i
            for i in range(len(entries))]
