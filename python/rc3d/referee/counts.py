"""What the referee did in a game, half by half, from its monitor stream: goals,
kick-ins, goal kicks, corners, free kicks, pass modes and drop balls per team, and
fouls by kind and team.

    python -m rc3d.referee.counts LOG... [--json OUT]
    python -m rc3d.referee.counts --monitor HOST:PORT [--save LOG] [--json OUT]

LOG holds one monitor message per line: the stock server's sparkmonitor.log
(REF_RECORD_LOG=1; it logs every 10th cycle), what --save wrote or what
`./run referee --monitor-log` wrote (every message); only each line's first list,
the game state, is read. Several LOGs give one table, side by side (e.g. the stock
server's half and simserver-lite's). --monitor follows a running server until
GameOver or the connection ends.

Rules: a goal is a rise of score_left / score_right; a kick-in, goal kick, corner,
free kick or pass mode is an entry into that play mode; a drop ball is PlayOn after
a kick-off or set piece that lasted 15 s of game time (the referee's drop timeout; a
kick taken earlier ends it sooner), measured between the messages that show the
changes, so to within one message period and a cycle (a mode set by the trainer
starts a cycle early): a kick taken that close to the timeout counts as a drop ball
(0.06 s in a stream of every message, 0.22 s in a sparkmonitor.log); a foul is a run
of (foul ...) records for one robot and kind with no gap over FOUL_GAP_S or one and
a half message periods (a held foul is reported every cycle it lasts).

One reader only: the stock server keeps one "already sent" state for the game
state and the fouls, shared by its monitor port (one message per cycle for every
connected client) and its logger, so each change and each foul record goes to
whichever of the two asks first. Count a stock game from its sparkmonitor.log with
nothing on the monitor port (UT agents given a monitor port connect there too), or
from --monitor with the log off (REF_RECORD_LOG unset). A full state every 3 s in
the log restores play mode and score, not the fouls.
"""
import argparse
import json
import select
import sys
from collections import Counter

from rc3d.referee.connection import FramedConnection
from rc3d.referee.monitor_log import MessageReader, log_line, play_mode_name

DROP_BALL_AFTER_S = 15.0
CYCLE_S = 0.02
FOLLOW_WAIT_S = 60.0  # a live stream silent this long is waited for again
FOUL_GAP_S = 0.1
SET_PIECES = {"KickIn": "kick_in", "goal_kick": "goal_kick", "corner_kick": "corner",
              "free_kick": "free_kick", "direct_free_kick": "free_kick", "pass": "pass_mode"}
# Listed even when 0 (other foul kinds appear when they happen).
ALWAYS = [f"{k}_{side}" for k in ("goals", "kick_in", "goal_kick", "corner", "free_kick",
                                  "pass_mode") for side in ("left", "right")] + ["drop_ball"] + [
    f"foul_{k}_{side}" for k in ("Touching", "IllegalDefence", "Incapable", "Charging",
                                 "SelfCollision") for side in ("left", "right")]
TIMED_OUT_MODES = ("KickOff", "KickIn", "goal_kick", "corner_kick", "free_kick",
                   "direct_free_kick")


def _kind_and_side(mode):
    """'KickIn_Left' -> ('kick_in', 'left'); None for modes that are not set pieces."""
    base, _, side = mode.rpartition("_")
    kind = SET_PIECES.get(base)
    return (kind, side.lower()) if kind and side.lower() in ("left", "right") else None


class GameCounts:
    """Feed monitor entries in order (MessageReader); `halves` holds the counts."""

    def __init__(self):
        self.halves = {}
        self.mode = None
        self.mode_since = None
        self.scores = None
        self.last_time = None
        self.steps = Counter()  # steps of game time between messages (0.01 s bins)
        self.last_foul = {}  # (half, kind, side, unum) -> game time of its last record

    def _half(self, entry):
        return self.halves.setdefault(str(entry.get("half", 1)), Counter(dict.fromkeys(ALWAYS, 0)))

    def feed(self, entry):
        counts, t = self._half(entry), entry["time"]
        if t is not None and self.last_time is not None and t - self.last_time > 1e-3:
            self.steps[round(t - self.last_time, 2)] += 1
        self.last_time = t if t is not None else self.last_time
        scores = (entry.get("score_left", 0), entry.get("score_right", 0))
        if self.scores is not None:
            counts["goals_left"] += max(0, scores[0] - self.scores[0])
            counts["goals_right"] += max(0, scores[1] - self.scores[1])
        self.scores = scores
        mode = entry.get("play_mode")
        mode = None if mode is None else play_mode_name(mode)
        if mode != self.mode:
            self._mode_change(counts, mode, t)
        for foul in entry["fouls"]:
            key = (str(entry.get("half", 1)), foul["type"], foul["side"], foul["unum"])
            gap_s = max(FOUL_GAP_S, 1.5 * self.period())  # a log skips messages
            if key not in self.last_foul or t - self.last_foul[key] > gap_s:
                counts[f"foul_{foul['type']}_{foul['side']}"] += 1
            self.last_foul[key] = t

    def period(self):
        """The stream's message period so far: its most common step of game time (the
        clock's start and trainer time changes are other steps), 0 before any."""
        return self.steps.most_common(1)[0][0] if self.steps else 0.0

    def _mode_change(self, counts, mode, t):
        piece = _kind_and_side(mode) if mode else None
        if piece:
            counts[f"{piece[0]}_{piece[1]}"] += 1
        if mode == "PlayOn" and self.mode and self.mode.startswith(TIMED_OUT_MODES) and \
                t is not None and self.mode_since is not None and \
                t - self.mode_since >= DROP_BALL_AFTER_S - self.period() - CYCLE_S - 1e-3:
            counts["drop_ball"] += 1
        self.mode, self.mode_since = mode, t

    def table(self):
        return side_by_side([("", self)])


def side_by_side(named):
    """A markdown table of [(name, GameCounts)]: a column per name and half."""
    columns = [(name, half, c.halves[half]) for name, c in named for half in sorted(c.halves)]
    keys = ALWAYS + sorted({k for _, _, h in columns for k in h} - set(ALWAYS))
    lines = ["| count | " + " | ".join(f"{name} half {half}".strip()
                                       for name, half, _ in columns) + " |",
             "|---|" + "---|" * len(columns)]
    for k in keys:
        lines.append(f"| {k} | " + " | ".join(str(h[k]) for _, _, h in columns) + " |")
    return "\n".join(lines)


def count_lines(lines):
    """GameCounts of monitor messages given as text lines."""
    reader, counts = MessageReader(scene=False), GameCounts()
    for line in lines:
        entry = reader.feed(line.strip()) if line.strip() else None
        if entry is not None:
            counts.feed(entry)
    return counts


def follow(host, port, save=None):
    """GameCounts of a live monitor stream, read until GameOver or its end."""
    try:
        conn = FramedConnection(host, port, "the monitor port", ConnectionError)
    except ConnectionError as e:
        raise SystemExit(f"counts: {e}")
    reader, counts = MessageReader(scene=False), GameCounts()
    out = open(save, "w") if save else None
    try:
        while counts.mode != "GameOver":
            select.select([conn], [], [], FOLLOW_WAIT_S)
            for text in conn.read_frames():
                if out:
                    out.write(log_line(text))
                entry = reader.feed(text)
                if entry is not None:
                    counts.feed(entry)
    except ConnectionError:
        pass  # the stream ended: count what came
    finally:
        conn.close()
        if out:
            out.close()
    return counts


def main():
    ap = argparse.ArgumentParser(prog="python3 -m rc3d.referee.counts", description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("logs", nargs="*", metavar="LOG", help="monitor messages, one per line")
    ap.add_argument("--monitor", metavar="HOST:PORT", help="follow a running server instead")
    ap.add_argument("--save", help="with --monitor: write every message here, one per line")
    ap.add_argument("--json", help="write the counts per half here ({LOG: {half: counts}} "
                    "for several LOGs)")
    a = ap.parse_args()
    if bool(a.logs) == bool(a.monitor):
        ap.error("give LOG files or --monitor HOST:PORT")
    if a.monitor:
        host, _, port = a.monitor.rpartition(":")
        if not host or not port.isdigit():
            ap.error(f"--monitor {a.monitor}: expected HOST:PORT")
        named = [(a.monitor, follow(host, int(port), a.save))]
    else:
        named = []
        for log in a.logs:
            try:
                with open(log, errors="replace") as f:
                    named.append((log, count_lines(f)))
            except OSError as e:
                sys.exit(f"counts: cannot read {log}: {e.strerror}")
    print(named[0][1].table() if len(named) == 1 else side_by_side(named))
    if a.json:
        out = {name: c.halves for name, c in named} if len(named) > 1 else named[0][1].halves
        with open(a.json, "w") as f:
            json.dump(out, f, indent=1, sort_keys=True)


if __name__ == "__main__":
    main()
