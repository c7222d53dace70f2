"""The monitor port client: trainer commands out; simserver-lite's rc3dGT ground
truth, or any server's scene graph, in (a reader thread). It also times the
scenario's pushes, which follow the samples as they arrive."""

import socket
import threading

from rc3d.runner.errors import RunnerError
from rc3d.runner.geometry import torso_angles
from rc3d.runner.ground_truth import ROBOT, parse_gt, parse_gt_ball
from rc3d.runner.scene import PLAY_ON, SceneTracker
from rc3d.wire import FrameDecoder, frame


class Monitor:
    """Trainer commands out, rc3dGT ground truth in (a reader thread)."""

    def __init__(self, host, port, track_scene=None):
        """track_scene: follow the scene graph always (True), never (False), or only
        while no rc3dGT message has come (None: servers without the stream)."""
        try:
            self.sock = socket.create_connection((host, port), timeout=5)
        except OSError as e:
            raise RunnerError(f"cannot connect to the monitor port {host}:{port}: {e}")
        self.sock.settimeout(1.0)
        self.samples = []  # (t, agent dict) for our robot
        self.messages = 0
        self.gt_messages = 0
        self.lock = threading.Lock()
        self.send_lock = threading.Lock()
        self.stop = False
        self.key = None
        self.gt_keys = set()  # robots (team, unum) in the last rc3dGT message
        self.scene = SceneTracker(*ROBOT)
        self.track_scene = track_scene
        self.scene_samples = []  # (game time, play mode, x, y, z, yaw, tilt deg)
        self.pushes = None  # a PushSender, fed with every sample once kicked off
        self.kicked_off = False  # set by the runner once it sent the kick-off
        self.gt_t0 = None  # rc3dGT time of the first sample after the kick-off
        self.thread = threading.Thread(target=self._read, daemon=True)
        self.thread.start()

    def send(self, *commands):
        # The reader thread sends pushes while the runner may send too.
        with self.send_lock:
            self.sock.sendall(b"".join(frame(c) for c in commands))

    def _read(self):
        decoder = FrameDecoder()
        while not self.stop:
            try:
                data = self.sock.recv(1 << 16)
            except socket.timeout:
                continue
            except OSError:
                return
            if not data:
                return
            decoder.feed(data)
            for payload in decoder.frames():
                self._handle(payload.decode(errors="replace"))

    def _handle(self, msg):
        """One monitor message: an rc3dGT sample, else (when followed) a scene update."""
        self.messages += 1
        if msg.startswith("(rc3dGT"):
            self.gt_messages += 1
            parsed = parse_gt(msg)
            if parsed:
                self.gt_keys = set(parsed[1])
            if parsed and self.key in parsed[1]:
                with self.lock:
                    self.samples.append((parsed[0], parsed[1][self.key]))
                self._feed_pushes_gt(parsed[0], parsed[1][self.key], parse_gt_ball(msg))
        elif self.track_scene or (self.track_scene is None and self.gt_messages == 0):
            if self.scene.feed(msg):
                pose = self.scene.torso_with_tilt()
                if pose is not None and self.scene.game_time_s is not None:
                    with self.lock:
                        self.scene_samples.append(
                            (self.scene.game_time_s, self.scene.play_mode, *pose))
                    if self.gt_messages == 0:
                        self._feed_pushes_scene(pose[:4])

    def _feed_pushes_gt(self, t, a, ball_xy):
        if self.pushes is None or not self.kicked_off:
            return
        if self.gt_t0 is None:
            self.gt_t0 = t
        self.pushes.feed(t - self.gt_t0, (*a["torso"], torso_angles(a["q"])[0]), ball_xy)

    def _feed_pushes_scene(self, pose):
        # The game clock is 0 at the kick-off (the runner reset it), frozen before.
        if self.pushes is None or not self.kicked_off or self.scene.play_mode != PLAY_ON:
            return
        self.pushes.feed(self.scene.game_time_s, pose)

    def robot_present(self):
        """Is our robot (self.key) in the scene: the last rc3dGT message, else the
        last full scene graph."""
        if self.gt_messages:
            return self.key in self.gt_keys
        return self.scene.path is not None

    def latest(self):
        with self.lock:
            return self.samples[-1] if self.samples else None

    def latest_scene(self):
        """Last scene-graph sample (game time, play mode, x, y, z, yaw, tilt deg), or None."""
        with self.lock:
            return self.scene_samples[-1] if self.scene_samples else None

    def close(self):
        self.stop = True
        try:
            self.sock.close()
        except OSError:
            pass
