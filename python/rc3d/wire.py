"""The SimSpark wire framing for the recording helpers of this folder: a 4-byte
big-endian length, then the payload (protocol.md §1). A closed connection raises
EOFError instead of looping on empty reads."""
import socket
import struct


def recv_exact(sock, n):
    data = bytearray()
    while len(data) < n:
        chunk = sock.recv(n - len(data))
        if not chunk:
            raise EOFError(f"connection closed after {len(data)} of {n} bytes")
        data += chunk
    return bytes(data)


def recv_frame(sock):
    """The next frame's payload, bytes."""
    return recv_exact(sock, struct.unpack(">I", recv_exact(sock, 4))[0])


def send_frame(sock, payload):
    """One frame; `payload` str or bytes."""
    data = payload.encode() if isinstance(payload, str) else payload
    sock.sendall(struct.pack(">I", len(data)) + data)


def connect(port, host="127.0.0.1"):
    """A TCP connection with Nagle off; SystemExit naming the address if refused."""
    try:
        sock = socket.create_connection((host, port), timeout=30)
    except OSError as e:
        raise SystemExit(f"cannot connect to {host}:{port}: {e}")
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return sock
