#!/usr/bin/env python3
"""lost_command_agent.py PORT K [SCENE [OUT]]: an agent that sends init after message 1
and (he1 1.0) after message K only, (syn) in every reply; prints whether hj1 moved in
messages K..K+5 and writes every message to OUT. Made the stock recording
tests/data/rcssserver3d-0.7.3/lost_command.txt (K = 20, SCENE rsg/agent/nao/nao.rsg):
the command arrives in the step in which the idle robot falls asleep and is lost."""
import socket, struct, sys, re
port = int(sys.argv[1]); K = int(sys.argv[2])
scene = sys.argv[3] if len(sys.argv) > 3 else 'rsg/agent/nao/nao_hetero.rsg 0'
def send(s, m):
    b = m.encode(); s.sendall(struct.pack('!I', len(b)) + b)
def recv(s):
    h = b''
    while len(h) < 4: h += s.recv(4 - len(h))
    n = struct.unpack('!I', h)[0]; d = b''
    while len(d) < n: d += s.recv(n - len(d))
    return d.decode()
s = socket.create_connection(('127.0.0.1', port))
send(s, '(scene %s)(syn)' % scene)
out = []
msgs = []
for k in range(1, K + 6):
    m = recv(s); msgs.append(m)
    hj = float(re.search(r'\(HJ \(n hj1\) \(ax ([-\d.]+)\)\)', m).group(1))
    if k >= K: out.append(hj)
    send(s, ('(init (unum 1)(teamname L))' if k == 1 else '(he1 1.0)' if k == K else '') + '(syn)')
open(sys.argv[4] if len(sys.argv) > 4 else "/dev/null", "w").write("\n".join(msgs) + "\n")
print(K, 'moved' if out[-1] != out[0] else 'LOST', out)
s.close()
