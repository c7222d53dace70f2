"""./run fidelity lost_command_agent PORT K [SCENE [OUT]]: an agent that sends init
after message 1 and (he1 1.0) after message K only, (syn) in every reply; prints whether hj1 moved in
messages K..K+5 and writes every message to OUT. Made the stock recording
tests/data/rcssserver3d-0.7.3/lost_command.txt (K = 20, SCENE rsg/agent/nao/nao.rsg):
the command arrives in the step in which the idle robot falls asleep and is lost."""
import re
import sys

from rc3d.wire import connect, recv_frame, send_frame

HJ1 = re.compile(r"\(HJ \(n hj1\) \(ax ([-\d.]+)\)\)")


def main():
    if len(sys.argv) < 3:
        sys.exit(__doc__)
    port, k_command = int(sys.argv[1]), int(sys.argv[2])
    scene = sys.argv[3] if len(sys.argv) > 3 else "rsg/agent/nao/nao_hetero.rsg 0"
    out_path = sys.argv[4] if len(sys.argv) > 4 else None
    sock = connect(port)
    send_frame(sock, f"(scene {scene})(syn)")
    messages, hj1 = [], []
    try:
        for k in range(1, k_command + 6):
            msg = recv_frame(sock).decode()
            messages.append(msg)
            m = HJ1.search(msg)
            if m is None:
                sys.exit(f"lost_command_agent.py: message {k} has no hj1: {msg[:120]}")
            if k >= k_command:
                hj1.append(float(m.group(1)))
            reply = ("(init (unum 1)(teamname L))" if k == 1 else
                     "(he1 1.0)" if k == k_command else "")
            send_frame(sock, reply + "(syn)")
    except EOFError as e:
        sys.exit(f"lost_command_agent.py: the server closed the connection ({e})")
    finally:
        sock.close()
    if out_path:
        with open(out_path, "w") as f:
            f.write("\n".join(messages) + "\n")
    print(k_command, "moved" if hj1[-1] != hj1[0] else "LOST", hj1)


if __name__ == "__main__":
    main()
