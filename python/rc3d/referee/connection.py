"""One framed TCP connection of the harness (agent or monitor port): Nagle off (a
command must reach the server before the replies sent after it), non-blocking reads
of whatever has arrived, blocking writes, and errors raised as the caller's own
exception class with what the connection is for."""
import socket

from rc3d.wire import FrameDecoder, frame


class FramedConnection:
    def __init__(self, host, port, what, error):
        """what: for messages ("agent L2", "the monitor port"); error: the exception
        class to raise."""
        self.what, self.error = what, error
        try:
            self.sock = socket.create_connection((host, port), timeout=10)
        except OSError as e:
            raise error(f"{what}: cannot connect to {host}:{port}: {e}")
        self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_NODELAY, 1)
        self.sock.setblocking(False)
        self.decoder = FrameDecoder()
        self.closed = False

    def fileno(self):
        return self.sock.fileno()

    def send_frames(self, payloads):
        """Each payload (str) as one frame, all in one write."""
        self.sock.setblocking(True)
        try:
            self.sock.sendall(b"".join(frame(p) for p in payloads))
        except OSError as e:
            raise self.error(f"{self.what}: the server closed the connection ({e})")
        finally:
            self.sock.setblocking(False)

    def read_frames(self):
        """The payloads (str) completed by what has arrived; [] if nothing has."""
        try:
            data = self.sock.recv(1 << 20)
        except (BlockingIOError, InterruptedError):
            return []
        except OSError as e:
            raise self.error(f"{self.what}: connection lost ({e})")
        if not data:
            self.closed = True
            raise self.error(f"{self.what}: the server closed the connection")
        # Prompt ACKs: the stock server's monitor socket keeps Nagle on, and its
        # messages would otherwise wait for our delayed ACK.
        if hasattr(socket, "TCP_QUICKACK"):
            self.sock.setsockopt(socket.IPPROTO_TCP, socket.TCP_QUICKACK, 1)
        self.decoder.feed(data)
        return [f.decode(errors="replace") for f in self.decoder.frames()]

    def close(self):
        self.closed = True
        try:
            self.sock.close()
        except OSError:
            pass
