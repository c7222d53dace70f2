"""Two scripted agents on one server, in a fixed order, for comparing servers with
several robots (the ODE trace of ode_trace/, FIDELITY.md "Several robots").

    ./run fidelity two_agents --port P --count N [--out DIR] [--gap X] [--facing]

Agent A connects and sends its scene; after A's 12th message (A beamed away from the
place where robots are built) agent B connects and sends its scene, and once the server
has accepted B (0.05 s later; run() can be told when) A answers, so that both servers
create B in the same cycle relative to A (the stock server reads a connection's first
message in the cycle after it accepts it). Each agent then answers every message of its own with the next
line of its script (sync mode: `(syn)` ends each reply). The scripts are made here:
both robots beamed side by side `--gap` m apart (0.2 m: their arms touch), both facing
+x, then sine velocities on every joint (B half a period later), so they push into
each other and fall. `--facing`: B stands `--gap` m ahead of A, turned to face it,
so that each sees the other's head, arms and feet (the noise-off vision session).
Every message each agent received goes to DIR/A.txt, DIR/B.txt.
"""
import argparse
import math
import os
import re
import select
import sys
import time

from rc3d.wire import connect, recv_frame, send_frame

JOINTS = ["he1", "he2", "lae1", "lae2", "lae3", "lae4", "rae1", "rae2", "rae3", "rae4",
          "lle1", "lle2", "lle3", "lle4", "lle5", "lle6", "rle1", "rle2", "rle3", "rle4",
          "rle5", "rle6"]


def script(unum, x, y, phase, count, rot_deg=0):
    """Line k = the reply to message k."""
    lines = []
    for k in range(1, count + 1):
        if k <= 8:
            # An agent's first 5 percept cycles are not waited for in sync mode (the
            # stock server goes on when the reply is not in yet, simserver-lite waits
            # 100 ms): nothing but (syn) then, so that no command depends on timing.
            cmd = ""
        elif k == 9:
            cmd = f"(init (unum {unum})(teamname Pair))"
        elif k <= 35:
            cmd = f"(beam {x} {y} {rot_deg})"
        else:
            t = (k - 35) * 0.02
            cmd = "".join(f"({j} {1.5 * math.sin(2 * math.pi * 0.7 * t + phase + i):.4f})"
                          for i, j in enumerate(JOINTS))
        lines.append(cmd + "(syn)")
    return lines


B_ACCEPT_WAIT_S = 0.05  # without word from the server: time enough for it to accept B


def run(port, count, gap=0.2, b_joins_after=12, b_accepted=None, facing=False):
    """The session against the server on `port`: (A's messages, B's messages), str.

    B connects after A's message `b_joins_after`, when A has been beamed away from the
    place where every robot is built (two robots built on top of each other explode in
    the stock server; simserver-lite moves the second one aside, a deviation). A
    answers once the server has accepted B: b_accepted() returns when it has (a test
    reads simserver-lite's "connected" log line); without it, B_ACCEPT_WAIT_S.
    facing: B `gap` m ahead of A (+x), facing it, instead of beside it."""
    sa = script(1, -2.0, 0.0, 0.0, count)
    if facing:
        sb = script(2, -2.0 + gap, 0.0, math.pi, count, rot_deg=180)
    else:
        sb = script(2, -2.0, gap, math.pi, count)
    scene = "(scene rsg/agent/nao/nao_hetero.rsg 0)(syn)"
    A = connect(port)
    send_frame(A, scene)
    got_a, got_b = [], []
    while len(got_a) < b_joins_after:
        got_a.append(recv_frame(A))
        if len(got_a) < b_joins_after:
            send_frame(A, sa[len(got_a) - 1])
    B = connect(port)
    send_frame(B, scene)
    if b_accepted is None:
        time.sleep(B_ACCEPT_WAIT_S)
    else:
        b_accepted()
    send_frame(A, sa[len(got_a) - 1])
    script_of = {A: (sa, got_a), B: (sb, got_b)}
    try:
        # Each agent answers its own k-th message with its own line k, whenever it
        # arrives; the server steps only when both have answered. Ends when A has
        # `count` messages (B, which started later, then has fewer).
        while len(got_a) < count and len(got_b) < count:
            ready, _, _ = select.select([A, B], [], [], 30.0)
            if not ready:
                print("two_agents.py: no message for 30 s", file=sys.stderr)
                break
            for sock in (A, B):
                lines, got = script_of[sock]
                if sock not in ready or len(got) >= count:
                    continue
                got.append(recv_frame(sock))
                if len(got) <= len(lines):
                    send_frame(sock, lines[len(got) - 1])
    except EOFError:
        print("two_agents.py: the server closed a connection", file=sys.stderr)
    A.close()
    B.close()
    decode = lambda got: [m.decode() if isinstance(m, bytes) else m for m in got]
    return decode(got_a), decode(got_b)


def without_time(message):
    """A message without its time stamp: what two servers with the vision noise off
    share, See and all."""
    return re.sub(r"\(time \(now [^)]*\)\)", "", message)


def comparable(message):
    """A message without its time stamp and with See reduced to its noise-free items
    (mypos, myorien, ballpos): what two servers with different vision noise share."""
    out = without_time(message)
    see = out.find("(See ")
    if see < 0:
        return out
    depth, end = 0, see
    for end in range(see, len(out)):
        depth += {"(": 1, ")": -1}.get(out[end], 0)
        if depth == 0:
            break
    truth = re.findall(r"\((?:mypos|myorien|ballpos) [^()]*\)", out[see:end + 1])
    return out[:see] + "(See " + " ".join(truth) + ")" + out[end + 1:]


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--port", type=int, required=True)
    ap.add_argument("--count", type=int, default=300)
    ap.add_argument("--gap", type=float, default=0.2)
    ap.add_argument("--facing", action="store_true", help="B ahead of A, facing it")
    ap.add_argument("--out", default=".")
    a = ap.parse_args()
    os.makedirs(a.out, exist_ok=True)
    got_a, got_b = run(a.port, a.count, a.gap, facing=a.facing)
    for name, got in (("A", got_a), ("B", got_b)):
        with open(os.path.join(a.out, name + ".txt"), "w") as f:
            for m in got:
                f.write(m + "\n")


if __name__ == "__main__":
    main()
