"""Where the monitor messages come from: a game log file (one message per line, the
stock sparkmonitor.log format; .gz and .bz2 read as such) or a live monitor port.
Each yields a Snapshot after every message that leaves a full scene to draw.

Bad input is a RenderError with a reason: a file that is not a monitor log, a log
with no full state, an unreachable or silent port. A log cut off in its last line is
drawn up to there, and the Report says where it stopped."""

import bz2
import gzip
import os
import re
import socket
import time
from collections import namedtuple

from rc3d.runner.scene import MonitorView
from rc3d.wire import FrameDecoder

# What one monitor message leaves on the screen: the game clock (s), half, team
# names, scores, the play mode's name, the ball (x, y, z) or None, the robots
# (RobotPose tuples) and where the message was (line of the log, or message count).
Snapshot = namedtuple("Snapshot", "time_s half team_left team_right score_left score_right "
                      "play_mode ball robots where")

_HOST_PORT = re.compile(r"^(?P<host>[^/\s:]+|\[[0-9a-fA-F:]+\]):(?P<port>\d{1,5})$")


class RenderError(Exception):
    """Bad input: the command stops with this message."""


class Report:
    """What reading a source met besides the snapshots, for the closing lines."""

    def __init__(self, name):
        self.name = name
        self.messages = 0  # monitor messages read
        self.skipped = []  # (where, reason) of lines that are not monitor messages
        self.updates_before_full = 0
        self.stopped = None  # why reading stopped early, or None

    def notes(self):
        """Lines for the user: where the source stopped and what was skipped."""
        out = []
        if self.updates_before_full:
            out.append(f"{self.name}: {self.updates_before_full} update(s) before the first "
                       "full state skipped (the log starts mid-stream)")
        for where, reason in self.skipped[:5]:
            out.append(f"{self.name}: {where} skipped: {reason}")
        if len(self.skipped) > 5:
            out.append(f"{self.name}: {len(self.skipped) - 5} more line(s) skipped")
        if self.stopped:
            out.append(f"{self.name}: {self.stopped}")
        return out


def parse_source(text):
    """('log', path) or ('live', (host, port)); RenderError if it is neither."""
    if os.path.exists(text):
        if os.path.isdir(text):
            raise RenderError(f"{text} is a directory, not a game log")
        return "log", text
    m = _HOST_PORT.match(text)
    if m and 0 < int(m.group("port")) < 65536:
        return "live", (m.group("host").strip("[]"), int(m.group("port")))
    raise RenderError(f"{text}: no such game log, and not HOST:PORT of a monitor port")


def snapshot(view, where):
    g = view.game
    return Snapshot(g.time_s if g.time_s is not None else 0.0, g.half, g.team_left,
                    g.team_right, g.score_left, g.score_right, g.play_mode_name(), view.ball(),
                    tuple(view.robots()), where)


def _open_text(path):
    if path.endswith(".gz"):
        return gzip.open(path, "rt", errors="replace")
    if path.endswith(".bz2"):
        return bz2.open(path, "rt", errors="replace")
    return open(path, errors="replace")


def log_snapshots(path, report):
    """Snapshots of a game log, in order. The first message line must be a monitor
    message (else RenderError: not a monitor log); a later line that is not one is
    skipped and reported, and when it is the last line the log counts as cut off
    there. RoboViz's draw-command lines ('[...') are skipped silently."""
    view = MonitorView()
    seen_message = False
    last_line, bad_last = 0, None
    try:
        with _open_text(path) as f:
            for n, line in enumerate(f, 1):
                last_line = n
                text = line.strip()
                if not text or text.startswith("["):
                    continue
                try:
                    view.feed(text)
                except ValueError as e:
                    if not seen_message:
                        raise RenderError(f"{path} is not a monitor log: line {n}: {e}")
                    report.skipped.append((f"line {n}", str(e)))
                    bad_last = (n, str(e), line.endswith("\n"))
                    continue
                seen_message = True
                report.messages += 1
                bad_last = None
                if view.root is not None:
                    yield snapshot(view, f"line {n}")
    except (OSError, EOFError) as e:  # unreadable, or a compressed file cut off
        raise RenderError(f"cannot read {path}: {e}")
    finally:
        report.updates_before_full = view.updates_before_full
    if not seen_message:
        raise RenderError(f"{path} is empty: no monitor message")
    if view.full_states == 0:
        raise RenderError(f"{path} has no full state (RSG): nothing to draw")
    if bad_last and bad_last[0] == last_line:
        report.skipped.pop()
        cut = "" if bad_last[2] else " (no line end)"
        report.stopped = (f"cut off in its last line {last_line}{cut}: {bad_last[1]}; "
                          "drew what came before it")


def _connect(host, port):
    try:
        sock = socket.create_connection((host, port), timeout=5)
    except OSError as e:
        raise RenderError(f"cannot connect to the monitor port {host}:{port}: {e}")
    sock.settimeout(0.5)
    return sock


def live_snapshots(host, port, report, idle_s=10.0):
    """Connects to a live monitor port now (RenderError if it cannot) and returns the
    snapshots from it, until the consumer stops taking them, the server closes the
    connection, nothing comes for `idle_s` seconds, or Ctrl-C."""
    return _read_live(_connect(host, port), host, port, report, idle_s)


def _read_live(sock, host, port, report, idle_s):
    view, decoder = MonitorView(), FrameDecoder()
    last_data = time.monotonic()
    try:
        while True:
            try:
                data = sock.recv(1 << 16)
            except socket.timeout:
                if time.monotonic() - last_data > idle_s:
                    if report.messages == 0:
                        raise RenderError(f"no monitor message from {host}:{port} in {idle_s:g} s")
                    report.stopped = f"no message for {idle_s:g} s: stopped reading"
                    return
                continue
            except OSError as e:
                report.stopped = f"connection lost: {e}"
                return
            if not data:
                report.stopped = "the server closed the connection"
                return
            last_data = time.monotonic()
            decoder.feed(data)
            for payload in decoder.frames():
                msg = payload.decode(errors="replace")
                if msg.startswith("(rc3dGT"):
                    continue  # simserver-lite's ground truth, for a monitor that asked
                report.messages += 1
                try:
                    view.feed(msg)
                except ValueError as e:
                    report.skipped.append((f"message {report.messages}", str(e)))
                    continue
                if view.root is None:
                    continue
                yield snapshot(view, f"message {report.messages}")
    except KeyboardInterrupt:
        report.stopped = "interrupted: drawing what came"
    finally:
        report.updates_before_full = view.updates_before_full
        sock.close()
