"""An agent that sends a fixed script, one frame per server message.

    ./run fidelity script_agent --port P --first FIRST.txt --script SENT.txt [--count N]

FIRST.txt (one line) is sent on connect (the scene); line k of SENT.txt is sent
after server message k (an empty line sends nothing). Used to run the command
stream of an older capture (e.g. tests/data/rcssserver3d/moving.sent.txt)
against the stock server through record.py.
"""
import argparse
import sys

from rc3d.wire import connect, recv_frame, send_frame


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--first", required=True)
    ap.add_argument("--script", required=True)
    ap.add_argument("--count", type=int, default=0, help="0 = every line of the script")
    a = ap.parse_args()
    with open(a.first) as f:
        first = f.read().strip("\n")
    with open(a.script) as f:
        lines = f.read().split("\n")
    if lines and lines[-1] == "":
        lines.pop()
    count = a.count or len(lines)
    if count > len(lines):
        sys.exit("script_agent.py: the script has %d lines, --count %d" % (len(lines), count))
    s = connect(a.port)

    send_frame(s, first)
    k = 0
    try:
        while k < count:
            recv_frame(s)
            k += 1
            if lines[k - 1]:
                send_frame(s, lines[k - 1])
    except EOFError:
        pass
    s.close()


if __name__ == "__main__":
    main()
