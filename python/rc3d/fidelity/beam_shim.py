"""A relay between one agent and a server (or record.py) that gives the agent the
common habit of beaming in every cycle before kick-off, and kicks off.

    ./run fidelity beam_shim --listen LP --server-port SP [--trainer-port TP]
                 [--kickoff-after K] [--kickoff '(kickOff Left)'] [--no-repeat]
                 [--ball K:DX:DY[:VX:VY] ...] [--log FILE] [--count N]

The agent connects to 127.0.0.1:LP (--listen 0: a port the kernel picks; once
listening the shim prints `beam_shim.py: listening on port LP` on stdout). The shim
connects to SP (the agent port of a server, or record.py's --listen port) and forwards 4-byte length-prefixed frames
both ways, one agent frame per server message (agents in sync mode). Once the
agent has sent a (beam x y rot), every later reply before message K gets that
same beam in front. After message K the trainer command goes to TP (a monitor
port, or record.py's --monitor-listen) just before the agent's reply, and the
beam repeats stop. `--ball K:DX:DY` (repeatable) puts the ball, after message K,
DX, DY metres from where the robot's torso last was (the `(mypos ..)` of a server with
ground truth in See, world frame): an agent that walks to the ball then walks where the
recording wants it to; with VX:VY the ball starts rolling at that velocity (m/s, world
frame), which moves it through the robot's view. `--log FILE` writes every server
message on a line of its own (message k on line k, as record.py), `--count N` closes
both connections after message N has been answered. Exit when either side closes. The
monitor output that comes back on TP is read and dropped, so a stock server never blocks
on it.
"""
import argparse
import re
import socket
import sys
import threading
import time

from rc3d.wire import connect, recv_frame, send_frame

BEAM = re.compile(rb"\(beam [^()]*\)")
MYPOS = re.compile(rb"\(mypos ([-\d.e]+) ([-\d.e]+) [-\d.e]+\)")


def ball_move(text):
    """'K:DX:DY[:VX:VY]' -> (K, DX, DY, VX, VY); argparse turns a ValueError into a
    usage error."""
    k, dx, dy, *v = text.split(":")
    if len(v) not in (0, 2):
        raise ValueError(text)
    vx, vy = (float(v[0]), float(v[1])) if v else (0.0, 0.0)
    return int(k), float(dx), float(dy), vx, vy


def drain(sock):
    """Read and drop whatever the monitor port sends until it closes."""
    try:
        while sock.recv(65536):
            pass
    except OSError:
        pass


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--listen", type=int, required=True, help="agent port (0: the kernel picks)")
    ap.add_argument("--server-port", type=int, required=True)
    ap.add_argument("--trainer-port", type=int, default=0)
    ap.add_argument("--kickoff-after", type=int, default=0, help="0 = never")
    ap.add_argument("--kickoff", default="(kickOff Left)")
    ap.add_argument("--no-repeat", action="store_true", help="relay the beams unchanged")
    ap.add_argument("--log", help="write every server message here, one per line")
    ap.add_argument("--count", type=int, default=0, help="stop after N messages (0 = never)")
    ap.add_argument("--ball", type=ball_move, action="append", default=[],
                    metavar="K:DX:DY[:VX:VY]",
                    help="after message K, the ball DX, DY m from the robot (needs mypos), "
                         "rolling at VX, VY m/s")
    a = ap.parse_args()
    if (a.kickoff_after or a.ball) and not a.trainer_port:
        sys.exit("beam_shim.py: --kickoff-after and --ball need --trainer-port")
    balls = {k: (dx, dy, vx, vy) for k, dx, dy, vx, vy in a.ball}
    lis = socket.socket()
    lis.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    lis.bind(("127.0.0.1", a.listen))
    lis.listen(1)
    print(f"beam_shim.py: listening on port {lis.getsockname()[1]}", flush=True)
    trainer = None
    if a.trainer_port:
        trainer = connect(a.trainer_port)
        trainer.settimeout(None)
        threading.Thread(target=drain, args=(trainer,), daemon=True).start()
    log = open(a.log, "wb") if a.log else None
    agent, _ = lis.accept()
    agent.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    server = connect(a.server_port)
    beam = None
    robot_xy = None
    k = 0
    try:
        send_frame(server, recv_frame(agent))  # the scene
        while True:
            message = recv_frame(server)
            send_frame(agent, message)
            k += 1
            if log:
                log.write(message.replace(b"\n", b" ") + b"\n")
            seen = MYPOS.search(message)
            if seen:
                robot_xy = (float(seen.group(1)), float(seen.group(2)))
            reply = recv_frame(agent)
            m = BEAM.search(reply)
            if m:
                beam = m.group(0)
            elif beam is not None and not a.no_repeat and (not a.kickoff_after or k < a.kickoff_after):
                reply = beam + reply
            if trainer is not None and k == a.kickoff_after:
                send_frame(trainer, a.kickoff.encode())
                time.sleep(0.003)
            if k in balls:
                if robot_xy is None:
                    sys.exit("beam_shim.py: --ball needs (mypos ..) in See (ground truth) before "
                             "message %d" % k)
                dx, dy, vx, vy = balls[k]
                x, y = robot_xy[0] + dx, robot_xy[1] + dy
                send_frame(trainer, "(ball (pos %.3f %.3f 0.042) (vel %g %g 0))" % (x, y, vx, vy))
                time.sleep(0.003)
            send_frame(server, reply)
            if k == a.count:
                break
    except (EOFError, ConnectionError):
        pass
    finally:
        if log:
            log.close()
        for s in (agent, server):
            s.close()
    print("beam_shim.py: %d messages relayed" % k, file=sys.stderr)


if __name__ == "__main__":
    main()
