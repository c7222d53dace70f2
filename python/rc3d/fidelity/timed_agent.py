"""./run fidelity timed_agent PORT FIRST.txt SENT.txt: replays a recording's command
stream (the first frame, then line k of SENT.txt after message k) against a sync-mode
server and prints
the wall time per cycle from message 10 to the last: the side-by-side speed of
simserver-lite and the stock rcssserver3d (FIDELITY.md, "Speed")."""
import sys
import time

from rc3d.wire import connect, recv_frame, send_frame


def main():
    if len(sys.argv) != 4:
        sys.exit(__doc__)
    port = int(sys.argv[1])
    with open(sys.argv[2]) as f:
        first = f.readline().strip()
    with open(sys.argv[3]) as f:
        sent = f.read().splitlines()
    if len(sent) <= 10:
        sys.exit(f"timed_agent.py: {sys.argv[3]} has {len(sent)} lines; more than 10 needed")
    sock = connect(port)
    send_frame(sock, first)
    stamps = []
    try:
        for line in sent:
            recv_frame(sock)
            stamps.append(time.monotonic())
            if line:
                send_frame(sock, line)
    except EOFError as e:
        sys.exit(f"timed_agent.py: the server closed the connection after {len(stamps)} "
                 f"messages ({e})")
    finally:
        sock.close()
    n = len(stamps)
    wall = stamps[-1] - stamps[9]
    print(f"{n} messages; messages 10-{n}: {1000 * wall / (n - 10):.2f} ms per cycle, "
          f"{0.02 * (n - 10) / wall:.0f}x real time")


if __name__ == "__main__":
    main()
