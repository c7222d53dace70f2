#!/usr/bin/env python3
"""A relay between one agent and a server (or record.py) that gives the agent the
common habit of beaming in every cycle before kick-off, and kicks off.

    beam_shim.py --listen LP --server-port SP [--trainer-port TP]
                 [--kickoff-after K] [--kickoff '(kickOff Left)'] [--no-repeat]

The agent connects to 127.0.0.1:LP; the shim connects to SP (the agent port of a
server, or record.py's --listen port) and forwards 4-byte length-prefixed frames
both ways, one agent frame per server message (agents in sync mode). Once the
agent has sent a (beam x y rot), every later reply before message K gets that
same beam in front. After message K the trainer command goes to TP (a monitor
port, or record.py's --monitor-listen) just before the agent's reply, and the
beam repeats stop. Exit when either side closes.
"""
import argparse
import re
import socket
import sys
import time

from frames import recv_frame, send_frame

BEAM = re.compile(rb"\(beam [^()]*\)")


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--listen", type=int, required=True)
    ap.add_argument("--server-port", type=int, required=True)
    ap.add_argument("--trainer-port", type=int, default=0)
    ap.add_argument("--kickoff-after", type=int, default=0, help="0 = never")
    ap.add_argument("--kickoff", default="(kickOff Left)")
    ap.add_argument("--no-repeat", action="store_true", help="relay the beams unchanged")
    a = ap.parse_args()
    if a.kickoff_after and not a.trainer_port:
        sys.exit("beam_shim.py: --kickoff-after needs --trainer-port")
    lis = socket.socket()
    lis.setsockopt(socket.SOL_SOCKET, socket.SO_REUSEADDR, 1)
    lis.bind(("127.0.0.1", a.listen))
    lis.listen(1)
    trainer = None
    if a.trainer_port:
        trainer = socket.create_connection(("127.0.0.1", a.trainer_port))
    agent, _ = lis.accept()
    server = socket.create_connection(("127.0.0.1", a.server_port))
    for s in (agent, server):
        s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    beam = None
    k = 0
    try:
        send_frame(server, recv_frame(agent))  # the scene
        while True:
            send_frame(agent, recv_frame(server))
            k += 1
            reply = recv_frame(agent)
            m = BEAM.search(reply)
            if m:
                beam = m.group(0)
            elif beam is not None and not a.no_repeat and (not a.kickoff_after or k < a.kickoff_after):
                reply = beam + reply
            if trainer is not None and k == a.kickoff_after:
                send_frame(trainer, a.kickoff.encode())
                time.sleep(0.003)
            send_frame(server, reply)
    except (EOFError, ConnectionError):
        pass
    print("beam_shim.py: %d messages relayed" % k, file=sys.stderr)


if __name__ == "__main__":
    main()
