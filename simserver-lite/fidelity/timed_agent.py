#!/usr/bin/env python3
"""timed_agent.py PORT FIRST.txt SENT.txt: replays a recording's command stream (the first
frame, then line k of SENT.txt after message k) against a sync-mode server and prints
the wall time per cycle from message 10 to the last: the side-by-side speed of
simserver-lite and the stock rcssserver3d (FIDELITY.md, "Speed")."""
import socket, struct, sys, time
port=int(sys.argv[1]); first=open(sys.argv[2]).readline().strip(); sent=open(sys.argv[3]).read().splitlines()
def send(s,m):
    b=m.encode(); s.sendall(struct.pack('!I',len(b))+b)
def recv(s):
    h=b''
    while len(h)<4: h+=s.recv(4-len(h))
    n=struct.unpack('!I',h)[0]; d=b''
    while len(d)<n: d+=s.recv(n-len(d))
    return d
s=socket.create_connection(('127.0.0.1',port)); s.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
send(s,first)
t=[]
for k,line in enumerate(sent):
    recv(s); t.append(time.monotonic())
    if line: send(s,line)
n=len(t)
print('%d messages; messages 10-%d: %.2f ms per cycle, %.0fx real time' % (n, n, 1000*(t[-1]-t[9])/(n-10), 0.02*(n-10)/(t[-1]-t[9])))
