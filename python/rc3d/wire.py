"""The SimSpark wire framing, the one copy of it on the Python side: every message on
the agent and the monitor port is a 4-byte big-endian length, then the payload
(protocol.md §1).

`frame` encodes, `FrameDecoder` cuts a byte stream read in arbitrary pieces into
payloads, and `recv_frame` / `send_frame` do one frame on a blocking socket (a closed
connection raises EOFError instead of looping on empty reads).
"""
import socket
import struct

_LENGTH = struct.Struct(">I")


def frame(payload):
    """One frame: the length prefix, then `payload` (str, UTF-8 encoded, or bytes)."""
    data = payload.encode() if isinstance(payload, str) else payload
    return _LENGTH.pack(len(data)) + data


class FrameDecoder:
    """Bytes in as they arrive (`feed`), whole payloads out (`frames`)."""

    def __init__(self):
        self._buffer = b""

    def feed(self, data):
        self._buffer += data

    def frames(self):
        """Every complete payload fed so far (bytes), in order; a partial one waits."""
        out = []
        while len(self._buffer) >= _LENGTH.size:
            (n,) = _LENGTH.unpack_from(self._buffer)
            if len(self._buffer) < _LENGTH.size + n:
                break
            out.append(self._buffer[_LENGTH.size:_LENGTH.size + n])
            self._buffer = self._buffer[_LENGTH.size + n:]
        return out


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
    return recv_exact(sock, _LENGTH.unpack(recv_exact(sock, _LENGTH.size))[0])


def send_frame(sock, payload):
    """One frame; `payload` str or bytes."""
    sock.sendall(frame(payload))


def connect(port, host="127.0.0.1"):
    """A TCP connection with Nagle off; SystemExit naming the address if refused (the
    fidelity tools' way of stopping with a message)."""
    try:
        sock = socket.create_connection((host, port), timeout=30)
    except OSError as e:
        raise SystemExit(f"cannot connect to {host}:{port}: {e}")
    sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
    return sock
