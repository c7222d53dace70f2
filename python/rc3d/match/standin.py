"""A scripted stand-in team for testing the match harness: N players in one process
that connect, init, beam to a line in their own half, answer every percept with
(syn) and otherwise stand. It exits when the server closes the connections, and on
SIGTERM.

    python3 -m rc3d.match.standin --port P --team NAME [--players N]
        [--mport M --goal-at T] [--mport M --killsim-at T] [--mport M --push-at T]

With the monitor port it can also act as a trainer once the game clock (its
percepts' GS) reaches T in PlayOn or a kick-off: --goal-at sends the ball into the
opponent goal (PlayOn, then the ball moving fast past the goal line), --killsim-at
shuts the server down (a server that dies mid-match), --push-at knocks its player 1
over (simserver-lite's rc3dPush). Each action happens once.
"""

import argparse
import re
import selectors
import signal

from rc3d.wire import FrameDecoder, connect, frame, send_frame

_GS_TIME = re.compile(rb"\(GS [^G]*?\(t ([-0-9.]+)\)")
_PLAY_MODE = re.compile(rb"\(pm (\w+)\)")
_SIDE = re.compile(rb"\(GS \(unum \d+\) \(team (left|right)\)")  # See names teams too
BEAM_MODES = (b"BeforeKickOff", b"Goal_Left", b"Goal_Right")
RUNNING_MODES = (b"PlayOn", b"KickOff_Left", b"KickOff_Right")


class Player:
    """One robot: scene on connect, init after the first percept, a beam whenever a
    mode that allows it starts, (syn) always."""

    def __init__(self, port, host, team, unum):
        self.sock = connect(port, host)
        self.sock.setblocking(False)
        self.team, self.unum = team, unum
        self.decoder = FrameDecoder()
        self.percepts = 0
        self.side = None
        self.mode = None
        self.beamed_in = None  # the beam-allowing mode already beamed in
        self.game_t = None
        send_frame(self.sock, f"(scene rsg/agent/nao/nao_hetero.rsg {(unum - 1) % 5})")

    def reply(self, percept):
        self.percepts += 1
        m = _SIDE.search(percept)
        if m:
            self.side = m.group(1).decode()
        m = _GS_TIME.search(percept)
        if m:
            self.game_t = float(m.group(1))
        m = _PLAY_MODE.search(percept)
        out = ""
        if self.percepts == 1:
            out += f"(init (unum {self.unum})(teamname {self.team}))"
        if m:
            self.mode = m.group(1)
        if self.mode not in BEAM_MODES:
            self.beamed_in = None
        elif self.side is not None and self.beamed_in != self.mode:
            # Own-team frame: a line across the own half, facing the opponent goal.
            out += f"(beam {-1.5 - 1.5 * self.unum:.2f} {(self.unum % 3 - 1) * 2.0:.2f} 0)"
            self.beamed_in = self.mode
        return out + "(syn)"


def trainer_actions(args):
    """[(game time, name)] of the trainer actions asked for, earliest first."""
    acts = [(args.goal_at, "goal"), (args.killsim_at, "killsim"), (args.push_at, "push")]
    return sorted((t, name) for t, name in acts if t is not None)


def trainer_commands(name, side):
    """The monitor commands of one action for a team playing on `side`."""
    sign = 1 if side == "left" else -1
    team = "Left" if side == "left" else "Right"
    if name == "goal":
        return ["(playMode PlayOn)",
                f"(ball (pos {sign * 13.5} 0.3 0.042) (vel {sign * 10.0} 0 0))"]
    if name == "push":
        return [f"(rc3dPush (team {team}) (unum 1) (impulse {sign * 6.0} 0 0))"]
    return ["(killsim)"]


def run(args):
    players = [Player(args.port, args.host, args.team, u) for u in range(1, args.players + 1)]
    sel = selectors.DefaultSelector()
    for p in players:
        sel.register(p.sock, selectors.EVENT_READ, p)
    actions = trainer_actions(args)
    trainer = connect(args.mport, args.host) if actions else None
    alive = len(players)
    while alive:
        for key, _ in sel.select(timeout=1.0):
            p = key.data
            try:
                data = p.sock.recv(1 << 16)
            except (BlockingIOError, InterruptedError):
                continue
            except OSError:
                data = b""
            if not data:
                sel.unregister(p.sock)
                p.sock.close()
                alive -= 1
                continue
            p.decoder.feed(data)
            for percept in p.decoder.frames():
                p.sock.setblocking(True)
                try:
                    p.sock.sendall(frame(p.reply(percept)))
                except OSError:
                    pass
                p.sock.setblocking(False)
        lead = players[0]
        while actions and lead.game_t is not None and lead.mode in RUNNING_MODES and \
                lead.game_t >= actions[0][0]:
            _, name = actions.pop(0)
            try:
                trainer.sendall(b"".join(frame(c) for c in trainer_commands(name, lead.side)))
            except OSError:
                pass
    if trainer:
        trainer.close()


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--host", default="127.0.0.1")
    ap.add_argument("--port", type=int, required=True, help="agent port")
    ap.add_argument("--mport", type=int, help="monitor port (for the trainer actions)")
    ap.add_argument("--team", required=True)
    ap.add_argument("--players", type=int, default=2)
    ap.add_argument("--goal-at", type=float, metavar="T")
    ap.add_argument("--killsim-at", type=float, metavar="T")
    ap.add_argument("--push-at", type=float, metavar="T")
    args = ap.parse_args()
    if not 1 <= args.players <= 11:
        ap.error("--players must be 1-11")
    if trainer_actions(args) and args.mport is None:
        ap.error("--goal-at/--killsim-at/--push-at need --mport")
    signal.signal(signal.SIGTERM, _exit_on_signal)
    try:
        run(args)
    except (KeyboardInterrupt, OSError):
        pass


def _exit_on_signal(signum, _frame):
    raise SystemExit(0)


if __name__ == "__main__":
    main()
