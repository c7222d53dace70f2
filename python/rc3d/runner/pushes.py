"""The push rule on the Python side: a scenario's pushes (rc3d-scenario json
"pushes": t_s since PlayOn, dir_rad, impulse_ns, frame) as monitor commands, sent
when their time has come. Over sockets the runner sends them from here; in process
rc3d-episode applies the same pushes itself, exactly at their cycle."""

import math

BALL_MASS_KG = 0.026  # SimSpark's soccer ball (BallMass of the monitor header)
BALL_RADIUS_M = 0.042
# Where the thrown ball's centre starts, from the torso centre: 1 cm into the
# robot on the side the push comes from. Front and back that is the torso box
# (0.10 x 0.10 x 0.18 m); at the sides the hanging arms stick out to about
# 0.138 m (measured: a ball at 0.19 m crosses the robot without a contact).
BALL_START_FRONT_M = 0.05 + BALL_RADIUS_M - 0.01
BALL_START_SIDE_M = 0.17
# Momentum the ball hands the robot per unit of its own: (1 + restitution) for a
# ball that bounces off a much heavier body; the ball-NAO contact's bounce is 0.8.
BALL_TRANSFER = 1.8
BALL_RESET_AFTER_S = 0.1  # the thrown ball is put back on the centre spot after this
BALL_RESET = "(ball (pos 0 0 0.042) (vel 0 0 0))"
THROW_SEEN_M = 0.05  # the ball this far from where it lay: the server ran the throw


def push_impulse(push, yaw_rad):
    """World-frame impulse (x, y) N*s of a scenario push: its direction turns with
    the torso's heading (World convention, 0 = facing +x) in the robot frame."""
    a = push["dir_rad"] + (yaw_rad if push.get("frame", "robot") == "robot" else 0.0)
    return push["impulse_ns"] * math.cos(a), push["impulse_ns"] * math.sin(a)


def push_commands(push, pose, method, team="Left", unum=1):
    """Monitor commands that give the robot at pose (x, y, z, yaw) the scenario's push.

    method "rc3dPush": simserver-lite's extension, the impulse on the torso centre.
    method "ball": any server's trainer command (ball (pos ..) (vel ..)): the ball
    put against the robot on the side the push comes from, moving at the speed
    whose momentum, times BALL_TRANSFER, is the impulse. It is placed 1 cm into the
    torso box (the arm at the sides) because a ball this fast crosses the robot in
    one 20 ms step: only a contact that exists at the step's collision check stops
    it. Measured on simserver-lite at 1.5 N*s standing: the whole-body momentum
    one cycle after the hit is 95 % (front) and 94 % (left) of rc3dPush's."""
    ix, iy = push_impulse(push, pose[3])
    if method == "rc3dPush":
        return [f"(rc3dPush (team {team}) (unum {unum}) (impulse {ix:.6f} {iy:.6f} 0))"]
    if method != "ball":
        raise ValueError(method)
    j = math.hypot(ix, iy)
    ux, uy = ix / j, iy / j
    side = abs(math.sin(math.atan2(iy, ix) - pose[3]))  # 0 front/back, 1 at a side
    d = BALL_START_FRONT_M + (BALL_START_SIDE_M - BALL_START_FRONT_M) * side
    speed = j / (BALL_TRANSFER * BALL_MASS_KG)
    return [f"(ball (pos {pose[0] - ux * d:.4f} {pose[1] - uy * d:.4f} {pose[2]:.4f}) "
            f"(vel {ux * speed:.4f} {uy * speed:.4f} 0))"]


class PushSender:
    """Sends a scenario's pushes when their time has come. Fed from the monitor's
    reader thread with the scenario time (s since PlayOn) and the torso pose of each
    sample, so it lags the server by the reader's reaction only (about a cycle in
    sync mode); rc3d-episode applies them exactly."""

    def __init__(self, pushes, method, send, detect=None):
        """method "rc3dPush" or "ball"; None = ask detect() at the first push."""
        self.pending = sorted(pushes, key=lambda p: p["t_s"])
        self.method = method
        self.detect = detect
        self.send = send
        self.sent = []  # (scenario time sent, push, commands)
        self.ball_reset_at = None
        # A thrown ball sent but not yet seen moved (ground-truth samples only): where
        # the ball was in the last sample before the throw.
        self.throw_from_xy = None

    def _throw_seen(self, t_s, ball_xy):
        """With ground truth, the reset's clock starts at the first sample that shows the
        thrown ball placed. Samples already on their way when the throw was sent were
        made before the server ran it: timed from those, the reset could reach the
        server in the same trainer cycle as the throw and cancel it."""
        if self.throw_from_xy is None or ball_xy is None:
            return
        if math.dist(ball_xy, self.throw_from_xy) > THROW_SEEN_M:
            self.throw_from_xy = None
            self.ball_reset_at = t_s + BALL_RESET_AFTER_S

    def feed(self, t_s, pose, ball_xy=None):
        """One sample at scenario time t_s, torso pose (x, y, z, yaw) and, from ground
        truth, the ball's (x, y): sends what is due (and the thrown ball's reset) and
        returns those commands."""
        out = []
        self._throw_seen(t_s, ball_xy)
        while self.pending and self.pending[0]["t_s"] <= t_s + 1e-9:
            push = self.pending.pop(0)
            if self.method is None:
                self.method = self.detect()
            cmds = push_commands(push, pose, self.method)
            self.sent.append((round(t_s, 3), push, cmds))
            out += cmds
            if self.method == "ball" and ball_xy is not None:
                self.throw_from_xy = ball_xy
                self.ball_reset_at = None
            elif self.method == "ball":
                self.ball_reset_at = t_s + BALL_RESET_AFTER_S
        if self.ball_reset_at is not None and t_s >= self.ball_reset_at and \
                not (self.pending and self.pending[0]["t_s"] <= t_s):
            out.append(BALL_RESET)
            self.ball_reset_at = None
        if out:
            self.send(*out)
        return out
