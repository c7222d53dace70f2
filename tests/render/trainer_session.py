#!/usr/bin/env python3
"""A scripted trainer session on a monitor port, timed by the game clock, so that it
does the same on any server: it made the game logs of tests/data/game-logs and the
render scenario test runs it against simserver-lite --record.

  trainer_session.py --port MONITOR_PORT [--host H] [--robots N] [--timeout S]

Once N robots (default 2) are on the field: (kickOff Left); at game time 2 s
(playMode PlayOn); at 4 s the ball to (3, 2) at rest; at 7 s the ball to (14.2, 0.3)
rolling at 3 m/s into the right goal (Goal_Left, score 1:0, then KickOff_Right); it
ends at game time 12 s. Prints each command with the game time it was sent at.
"""

import argparse
import socket
import sys
import time

from rc3d.runner.scene import MonitorView
from rc3d.wire import FrameDecoder, frame

# (game time s, command), after the kick-off.
TIMELINE = [
    (2.0, "(playMode PlayOn)"),
    (4.0, "(ball (pos 3 2 0.042) (vel 0 0 0))"),
    (7.0, "(ball (pos 14.2 0.3 0.042) (vel 3 0 0))"),
]
END_S = 12.0


def main():
    p = argparse.ArgumentParser()
    p.add_argument("--port", type=int, required=True)
    p.add_argument("--host", default="127.0.0.1")
    p.add_argument("--robots", type=int, default=2)
    p.add_argument("--timeout", type=float, default=120.0, help="wall seconds in all")
    args = p.parse_args()
    sock = socket.create_connection((args.host, args.port), timeout=10)
    sock.settimeout(1.0)
    view, decoder = MonitorView(), FrameDecoder()
    todo = list(TIMELINE)
    kicked_off = False
    deadline = time.monotonic() + args.timeout
    while time.monotonic() < deadline:
        try:
            data = sock.recv(1 << 16)
        except socket.timeout:
            continue
        if not data:
            print("trainer_session: the server closed the monitor port", file=sys.stderr)
            return 1
        decoder.feed(data)
        for payload in decoder.frames():
            msg = payload.decode(errors="replace")
            if msg.startswith("(rc3dGT"):
                continue
            view.feed(msg)
        t = view.game.time_s or 0.0
        if not kicked_off:
            if len(view.robots()) >= args.robots:
                sock.sendall(frame("(kickOff Left)"))
                print(f"trainer_session: {t:.2f} (kickOff Left)", flush=True)
                kicked_off = True
            continue
        while todo and t >= todo[0][0]:
            sock.sendall(frame(todo[0][1]))
            print(f"trainer_session: {t:.2f} {todo[0][1]}", flush=True)
            todo.pop(0)
        if not todo and t >= END_S:
            print(f"trainer_session: {t:.2f} done", flush=True)
            return 0
    print("trainer_session: timed out", file=sys.stderr)
    return 1


if __name__ == "__main__":
    sys.exit(main())
