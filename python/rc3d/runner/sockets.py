"""Scenario runner: simserver-lite (or any server) + rc3d-agent, ground truth, report.

Used by ./run scenario NAME and ./run bench. Standard library + matplotlib
(Debian's python3-matplotlib, run with /usr/bin/python3).
"""

import argparse
import json
import math
import os
import queue
import re
import socket
import struct
import subprocess
import sys
import threading
import time

FALL_TORSO_Z_M = 0.25  # the referee's "not standing" height (protocol.md §8)
STAND_TILT_DEG = 15.0
STAND_SPEED_MPS = 0.05


class RunnerError(Exception):
    """A run that cannot go on, with the reason for the user."""


def parse_seeds(text):
    """'1-5' or '1,3,7' -> [1, 2, 3, 4, 5] / [1, 3, 7] (an argparse type: a bad text
    raises ArgumentTypeError naming it)."""
    seeds = []
    for part in str(text).split(","):
        lo, dash, hi = (x.strip() for x in part.partition("-"))
        if not lo.isdigit() or (dash and not hi.isdigit()) or (hi and int(hi) < int(lo)):
            raise argparse.ArgumentTypeError(
                f"seeds {text!r}: expected N, N-M or a comma list of them (N >= 0)")
        seeds += list(range(int(lo), int(hi) + 1)) if dash else [int(lo)]
    return seeds


# ----------------------------------------------------------------- processes


def tool(build, *parts):
    path = os.path.join(build, *parts)
    if not os.access(path, os.X_OK):
        raise RunnerError(f"{path} is not built (run ./run build)")
    return path


def load_scenario(build, name):
    """Validated scenario as a dict (rc3d-scenario json); errors are file:line: reason."""
    exe = tool(build, "scenarios", "rc3d-scenario")
    proc = subprocess.run([exe, "json", name], capture_output=True, text=True)
    if proc.returncode != 0:
        raise RunnerError(proc.stderr.strip() or f"rc3d-scenario failed on {name}")
    return json.loads(proc.stdout)


def start_server(build, out_dir, seed=1, vision_ground_truth=False):
    exe = tool(build, "simserver-lite", "simserver-lite")
    log = open(os.path.join(out_dir, "server.log"), "w")
    cmd = [exe, "--agent-port", "0", "--monitor-port", "0", "--sync", "--seed", str(seed),
           "--sync-timeout", "10", "--log", os.path.join(out_dir, "server_log.csv")]
    if vision_ground_truth:
        cmd.append("--ground-truth-in-see")
    proc = subprocess.Popen(cmd, stdout=subprocess.PIPE, stderr=log, text=True)
    lines = queue.Queue()
    threading.Thread(target=lambda: [lines.put(l) for l in proc.stdout], daemon=True).start()
    deadline = time.time() + 15
    while time.time() < deadline:
        try:
            line = lines.get(timeout=0.2)
        except queue.Empty:
            if proc.poll() is not None:
                break
            continue
        m = re.search(r"agent port (\d+) monitor port (\d+)", line)
        if m:
            return proc, int(m.group(1)), int(m.group(2)), " ".join(cmd)
    proc.kill()
    raise RunnerError("simserver-lite did not print its ports (see server.log)")


# ----------------------------------------------------------------- monitor port


def frame(msg):
    data = msg.encode()
    return struct.pack(">I", len(data)) + data


_NUM = r"(-?[0-9.eE+-]+)"


def parse_gt(msg):
    """One (rc3dGT ...) message (simserver-lite/README.md) -> (t, {(team, unum): dict})."""
    m = re.match(r"\(rc3dGT \(t " + _NUM + r"\)", msg)
    if not m:
        return None
    t = float(m.group(1))
    agents = {}
    for a in re.finditer(r"\(agent \(team (\w+)\) \(unum (\d+)\) \(torso ([^)]*)\) \(com ([^)]*)\)"
                         r" \(lfoot ([^)]*)\) \(rfoot ([^)]*)\)\)", msg):
        torso = [float(v) for v in a.group(3).split()]
        com = [float(v) for v in a.group(4).split()]
        lf = [float(v) for v in a.group(5).split()]
        rf = [float(v) for v in a.group(6).split()]
        agents[(a.group(1).lower(), int(a.group(2)))] = {
            "torso": torso[:3], "q": torso[3:7], "com": com, "lfoot": lf, "rfoot": rf}
    return t, agents


def quat_rotate(q, v):
    w, x, y, z = q
    # R v for the unit quaternion (w, x, y, z)
    tx = 2 * (y * v[2] - z * v[1])
    ty = 2 * (z * v[0] - x * v[2])
    tz = 2 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz),
            v[2] + w * tz + (x * ty - y * tx))


def torso_angles(q):
    """(yaw, roll, pitch) of the torso from its world quaternion; frames of agent/frames.hpp."""
    fwd = quat_rotate(q, (0, 1, 0))
    yaw = math.atan2(fwd[1], fwd[0])
    # world up in the torso frame = R^T z: rotate by the conjugate
    up = quat_rotate((q[0], -q[1], -q[2], -q[3]), (0, 0, 1))
    pitch = math.atan2(-up[1], up[2])
    roll = math.atan2(-up[0], up[2])
    return yaw, roll, pitch


# ----------------------------------------------------------------- pushes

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


BALL_RESET = "(ball (pos 0 0 0.042) (vel 0 0 0))"


class PushSender:
    """Sends a scenario's pushes (rc3d-scenario json "pushes") when their time has
    come. Fed from the monitor's reader thread with the scenario time (s since
    PlayOn) and the torso pose of each sample, so it lags the server by the reader's
    reaction only (about a cycle in sync mode); rc3d-episode applies them exactly."""

    def __init__(self, pushes, method, send, detect=None):
        """method "rc3dPush" or "ball"; None = ask detect() at the first push."""
        self.pending = sorted(pushes, key=lambda p: p["t_s"])
        self.method = method
        self.detect = detect
        self.send = send
        self.sent = []  # (scenario time sent, push, commands)
        self.ball_reset_at = None

    def feed(self, t_s, pose):
        out = []
        while self.pending and self.pending[0]["t_s"] <= t_s + 1e-9:
            push = self.pending.pop(0)
            if self.method is None:
                self.method = self.detect()
            cmds = push_commands(push, pose, self.method)
            self.sent.append((round(t_s, 3), push, cmds))
            out += cmds
            if self.method == "ball":
                self.ball_reset_at = t_s + BALL_RESET_AFTER_S
        if self.ball_reset_at is not None and t_s >= self.ball_reset_at and \
                not (self.pending and self.pending[0]["t_s"] <= t_s):
            out.append(BALL_RESET)
            self.ball_reset_at = None
        if out:
            self.send(*out)
        return out


class Monitor:
    """Trainer commands out, rc3dGT ground truth in (a reader thread)."""

    def __init__(self, host, port, track_scene=None):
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
        # Scene-graph positions: for servers without rc3dGT; None = only while no
        # rc3dGT message has been seen.
        import rc3d_scene
        self.scene = rc3d_scene.SceneTracker("left", 1)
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
        buf = b""
        while not self.stop:
            try:
                data = self.sock.recv(1 << 16)
            except socket.timeout:
                continue
            except OSError:
                return
            if not data:
                return
            buf += data
            while len(buf) >= 4:
                n = struct.unpack(">I", buf[:4])[0]
                if len(buf) < 4 + n:
                    break
                msg = buf[4:4 + n].decode(errors="replace")
                buf = buf[4 + n:]
                self.messages += 1
                if msg.startswith("(rc3dGT"):
                    self.gt_messages += 1
                    parsed = parse_gt(msg)
                    if parsed:
                        self.gt_keys = set(parsed[1])
                    if parsed and self.key in parsed[1]:
                        with self.lock:
                            self.samples.append((parsed[0], parsed[1][self.key]))
                        self._feed_pushes_gt(parsed[0], parsed[1][self.key])
                elif self.track_scene or (self.track_scene is None and self.gt_messages == 0):
                    if self.scene.feed(msg):
                        pose = self.scene.torso_with_tilt()
                        if pose is not None and self.scene.game_time_s is not None:
                            with self.lock:
                                self.scene_samples.append(
                                    (self.scene.game_time_s, self.scene.play_mode, *pose))
                            if self.gt_messages == 0:
                                self._feed_pushes_scene(pose[:4])

    def _feed_pushes_gt(self, t, a):
        if self.pushes is None or not self.kicked_off:
            return
        if self.gt_t0 is None:
            self.gt_t0 = t
        self.pushes.feed(t - self.gt_t0, (*a["torso"], torso_angles(a["q"])[0]))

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


# Trainer commands that put a long-lived server's game back before a run: the
# clock stops (BeforeKickOff freezes it, protocol.md §9.2) and restarts from 0, so
# a server that ran many scenarios never reaches half time or GameOver. Both the
# stock rcssserver3d (TrainerCommandParser) and simserver-lite accept them.
RESET_COMMANDS = ("(playMode BeforeKickOff)", "(time 0)")
ROBOT_GONE_TIMEOUT_S = 30.0


def reset_game(monitor, log, timeout_s=ROBOT_GONE_TIMEOUT_S):
    """Reset the game and wait until no robot with our team side and number is left
    in the scene (the previous run's agent, until the server drops it)."""
    monitor.send(*RESET_COMMANDS)
    waited = wait_robot_gone(monitor, timeout_s)
    log(f"    game reset: {''.join(RESET_COMMANDS)}; previous robot gone after {waited:.1f} s")
    return waited


def wait_robot_gone(monitor, timeout_s):
    """Seconds until the scene (rc3dGT, else a full scene graph) shows no robot
    monitor.key; asks for a full state every second."""
    t0 = asked = time.time()
    while True:
        seen = monitor.gt_messages > 0 or monitor.scene.full_states > 0
        if seen and not monitor.robot_present():
            return time.time() - t0
        if time.time() - t0 > timeout_s:
            raise RunnerError(f"a robot {monitor.key[0]} {monitor.key[1]} is still on the field "
                              f"after {timeout_s:g} s: another agent holds that number on "
                              "this server")
        if time.time() - asked > 1.0:
            monitor.send("(reqfullstate)")
            asked = time.time()
        time.sleep(0.05)


# ----------------------------------------------------------------- agent log


def csv_row(header, parts):
    """One CSV row as a dict: numbers as floats, anything else as the text."""
    row = {}
    for k, v in zip(header, parts):
        try:
            row[k] = float(v)
        except ValueError:
            row[k] = v
    return row


def read_csv(path):
    if not os.path.exists(path):
        return []
    with open(path) as f:
        header = f.readline().strip().split(",")
        rows = []
        for line in f:
            parts = line.strip().split(",")
            if len(parts) == len(header):
                rows.append(csv_row(header, parts))
    return rows


# ----------------------------------------------------------------- metrics


def unwrap(angles):
    out, prev, acc = [], None, 0.0
    for a in angles:
        if prev is not None:
            d = a - prev
            d = (d + math.pi) % (2 * math.pi) - math.pi
            acc += d
        else:
            acc = a
        out.append(acc)
        prev = a
    return out


def at_time(track, t):
    """Sample of track [(t, x, y, yaw_unwrapped)] nearest to t."""
    best = min(track, key=lambda s: abs(s[0] - t))
    return best


def rms(values):
    values = [v for v in values if v == v]
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else None


def wrap_angle(a):
    return (a + math.pi) % (2 * math.pi) - math.pi


def cycle_of(t_s):
    """A time as a whole number of 20 ms cycles (both clocks tick in cycles)."""
    return int(round(t_s / 0.02))


POSE_KEYS = ("est_x_m", "est_y_m", "est_yaw_rad", "odo_x_m", "odo_y_m", "odo_yaw_rad", "yaw_rad")


def agent_at(by_cycle, t_s):
    """The agent's row at time t_s, from rows keyed by cycle_of: a row of its own at a
    whole cycle; between two cycles the pose keys (POSE_KEYS, headings along the
    short way) linearly interpolated, the rest from the earlier row. None outside."""
    x = t_s / 0.02
    k = math.floor(x + 1e-6)
    frac = x - k
    a = by_cycle.get(k)
    if a is None or frac < 1e-6:
        return a
    b = by_cycle.get(k + 1)
    if b is None:
        return None
    row = dict(a)
    for key in POSE_KEYS:
        va, vb = a.get(key), b.get(key)
        if isinstance(va, float) and isinstance(vb, float):
            d = wrap_angle(vb - va) if key.endswith("yaw_rad") else vb - va
            row[key] = va + frac * d
    return row


CLOCK_SHIFTS_S = tuple(k * 0.005 for k in range(-12, 13))  # +-0.06 s in quarter cycles


def clock_shift_s(truth_rows, agent_rows, shifts=CLOCK_SHIFTS_S):
    """The scene graph's game clock and the agent's scenario time can differ by a
    cycle or two, and not by whole cycles (the stock server's scene graph after a
    game reset lagged by about half a cycle: 3 deg of a 170 deg/s turn). The shift
    that best lines up the agent's gyro heading (yaw_rad, independent of its pose
    estimate, interpolated between cycles) with the truth's heading changes."""
    by_t = {cycle_of(r["t_s"]): r for r in agent_rows if r.get("t_s", 0) > 0}

    def spread(shift):
        d = [wrap_angle(a["yaw_rad"] - t["yaw_rad"]) for t in truth_rows
             if t["t_s"] > 0 and (a := agent_at(by_t, t["t_s"] + shift)) is not None]
        if len(d) < 10:
            return float("inf")
        mean = math.atan2(sum(math.sin(x) for x in d), sum(math.cos(x) for x in d))
        return sum(wrap_angle(x - mean) ** 2 for x in d) / len(d)

    return min(shifts, key=spread)


def localisation_metrics(truth_rows, agent_rows, shift_s=0.0):
    """How far the agent's own pose (est_*, the one it acts on) and its walk
    odometry alone (odo_*) were from the truth, per cycle while the scenario ran:
    RMS and max of the position and heading errors, over all of the run and
    over the cycles with a walk command. The truth row at t pairs with the agent
    row at t + shift_s. None without ground truth."""
    by_t = {cycle_of(r["t_s"]): r for r in agent_rows
            if r.get("t_s", 0) > 0 and isinstance(r.get("est_x_m"), float)}
    pairs = [(t, agent_at(by_t, t["t_s"] + shift_s)) for t in truth_rows if t["t_s"] > 0]
    pairs = [(t, a) for t, a in pairs if a is not None]
    if not pairs:
        return None

    def errors(prefix, rows):
        pos = [math.hypot(a[prefix + "x_m"] - t["torso_x_m"], a[prefix + "y_m"] - t["torso_y_m"])
               for t, a in rows]
        yaw = [abs(math.degrees(wrap_angle(a[prefix + "yaw_rad"] - t["yaw_rad"])))
               for t, a in rows]
        return {"rms_m": round(rms(pos), 4), "max_m": round(max(pos), 4),
                "rms_deg": round(rms(yaw), 3), "max_deg": round(max(yaw), 3),
                "samples": len(rows)}

    # Walking: a walk command, the agent upright (fall_state 0) and the torso up.
    walking = [(t, a) for t, a in pairs
               if abs(a["cmd_vx_mps"]) + abs(a["cmd_vy_mps"]) + abs(a["cmd_omega_rps"]) > 0
               and a.get("fall_state", 0) == 0 and t.get("torso_z_m", 1.0) > FALL_TORSO_Z_M]
    out = {"estimate": errors("est_", pairs)}
    if walking:
        out["estimate_walking"] = errors("est_", walking)
    if isinstance(pairs[0][1].get("odo_x_m"), float):
        out["odometry"] = errors("odo_", pairs)
    return out


def compute_metrics(scn, track, truth_rows, agent_rows, summary, source, scene_rows=()):
    """track: [(t since PlayOn, x, y, yaw unwrapped)] from ground truth or the agent."""
    m = {"position_source": source}
    if not track:
        m["error"] = "no positions recorded"
        return m
    t_end = track[-1][0]
    start = at_time(track, 0.0)
    end = track[-1]
    # Path length from samples 0.1 s apart (ignores the step-by-step sway).
    length, last = 0.0, None
    for s in track:
        if s[0] < 0:
            continue
        if last is None or s[0] - last[0] >= 0.1:
            if last is not None:
                length += math.hypot(s[1] - last[1], s[2] - last[2])
            last = s
    m["distance_m"] = round(length, 4)
    m["displacement_m"] = round(math.hypot(end[1] - start[1], end[2] - start[2]), 4)
    m["start_xy_m"] = [round(start[1], 4), round(start[2], 4)]
    m["end_xy_m"] = [round(end[1], 4), round(end[2], 4)]
    meas = scn["measure"]
    if "speed" in meas:
        t0, t1 = meas["speed"]["from_s"], meas["speed"]["to_s"]
        covered = track[0][0] <= t0 + 0.05 and track[-1][0] >= t1 - 0.05
        a, b = at_time(track, t0), at_time(track, min(t1, t_end))
        dt = b[0] - a[0]
        m["speed_window_s"] = [round(a[0], 3), round(b[0], 3)]
        if dt > 0:
            dx, dy = b[1] - a[1], b[2] - a[2]
            speed = round(math.hypot(dx, dy) / dt, 4)
            # Component along the commanded direction, in the robot's start heading.
            cmd = [e for e in scn["timeline"] if e["t_s"] <= t0][-1]
            v = math.hypot(cmd["vx_mps"], cmd["vy_mps"])
            along = None
            if v > 0:
                h = start[3]
                ux = (cmd["vx_mps"] * math.cos(h) - cmd["vy_mps"] * math.sin(h)) / v
                uy = (cmd["vx_mps"] * math.sin(h) + cmd["vy_mps"] * math.cos(h)) / v
                along = round((dx * ux + dy * uy) / dt, 4)
            if covered:
                m["speed_mps"] = speed
                m["speed_along_command_mps"] = along
            else:
                # The run ended (a fall) inside the window: no Table 2 speed.
                m["speed_mps"] = None
                m["speed_until_stop_mps"] = speed
                m["speed_window_incomplete"] = True
    if "turn" in meas:
        n = meas["turn"]["turns"]
        t0 = meas["turn"]["from_s"]
        base = at_time(track, t0)
        done_t = None
        for s in track:
            if s[0] >= base[0] and abs(s[3] - base[3]) >= 2 * math.pi * n:
                done_t = s[0]
                break
        if done_t is not None:
            m["turn_time_s"] = round(done_t - base[0], 3)
            m["turn_dps"] = round(360.0 * n / (done_t - base[0]), 3)
            m["turns_completed"] = n
        else:
            span = end[0] - base[0]
            turned = abs(end[3] - base[3])
            m["turns_completed"] = round(turned / (2 * math.pi), 3)
            m["turn_dps"] = round(math.degrees(turned) / span, 3) if span > 0 else 0.0
            m["turn_incomplete"] = True
    if "return_to_start" in meas:
        err = math.hypot(end[1] - start[1], end[2] - start[2])
        m["final_position_error_m"] = round(err, 4)
        m["final_position_error_max_m"] = meas["return_to_start"]["max_error_m"]
        m["returned_to_start"] = err <= meas["return_to_start"]["max_error_m"]
    # Falls: the agent's detector, confirmed by ground truth where there is some.
    gt_falls = 0
    if truth_rows:
        down = False
        for r in truth_rows:
            if r["t_s"] < 0:
                continue
            if not down and r["torso_z_m"] < FALL_TORSO_Z_M:
                gt_falls += 1
                down = True
            elif down and r["torso_z_m"] > FALL_TORSO_Z_M + 0.05:
                down = False
        m["falls_ground_truth"] = gt_falls
    elif scene_rows:
        down = False
        for r in scene_rows:
            if not down and r["torso_z_m"] < FALL_TORSO_Z_M:
                gt_falls += 1
                down = True
            elif down and r["torso_z_m"] > FALL_TORSO_Z_M + 0.05:
                down = False
        m["falls_scene_graph"] = gt_falls
    m["falls_agent"] = summary.get("falls", 0) if summary else None
    m["falls"] = max(gt_falls, m["falls_agent"] or 0)
    # Trunk attitude RMS while the scenario ran.
    run_rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    if run_rows:
        m["trunk_pitch_rms_deg"] = round(math.degrees(rms([r["pitch_rad"] for r in run_rows])), 3)
        m["trunk_roll_rms_deg"] = round(math.degrees(rms([r["roll_rad"] for r in run_rows])), 3)
    if truth_rows:
        tr = [r for r in truth_rows if r["t_s"] > 0]
        if tr:
            m["trunk_pitch_rms_deg_ground_truth"] = round(
                math.degrees(rms([r["pitch_rad"] for r in tr])), 3)
            m["trunk_roll_rms_deg_ground_truth"] = round(
                math.degrees(rms([r["roll_rad"] for r in tr])), 3)
    if meas.get("stand_at_end") and truth_rows:
        last = [r for r in truth_rows if r["t_s"] >= t_end - 1.0]
        if len(last) >= 2:
            sp = math.hypot(last[-1]["torso_x_m"] - last[0]["torso_x_m"],
                            last[-1]["torso_y_m"] - last[0]["torso_y_m"]) / max(
                last[-1]["t_s"] - last[0]["t_s"], 1e-6)
            tilt = max(math.degrees(math.hypot(r["roll_rad"], r["pitch_rad"])) for r in last)
            m["stand_at_end"] = {"torso_z_m": round(last[-1]["torso_z_m"], 4),
                                 "speed_mps": round(sp, 4), "max_tilt_deg": round(tilt, 3),
                                 "stable": last[-1]["torso_z_m"] > FALL_TORSO_Z_M and
                                 sp < STAND_SPEED_MPS and tilt < STAND_TILT_DEG}
    # The agent's own pose against the truth: ground truth, else the scene graph
    # (its game clock matches the agent's scenario time to a cycle or two).
    shift = 0.0 if truth_rows else clock_shift_s(list(scene_rows), agent_rows)
    loc = localisation_metrics(truth_rows or list(scene_rows), agent_rows, shift)
    if loc:
        loc["truth"] = ("ground truth" if truth_rows else
                        f"scene graph, its clock shifted by {shift:+.3f} s to the agent's "
                        "(the shift that best lines up the gyro heading)")
        m["localisation"] = loc
    if "min_distance_m" in meas:
        m["min_distance_m"] = meas["min_distance_m"]
        m["covered_min_distance"] = m["displacement_m"] >= meas["min_distance_m"]
    return m


# ----------------------------------------------------------------- the run


def command_text(scn):
    parts = []
    for e in scn["timeline"]:
        if e["action"] == "go_to_start":
            parts.append(f"{e['t_s']:g}s: go to start")
        else:
            parts.append(f"{e['t_s']:g}s: ({e['vx_mps']:g}, {e['vy_mps']:g}) m/s "
                         f"{e['omega_dps']:g} deg/s")
    return "; ".join(parts)


def run_scenario(name, build, results_root, server=None, monitor_port=None, quiet=False,
                 seed=1, plots=True, vision_ground_truth=False, track_scene=None,
                 walk_params=None, robot_type=None, push_method=None):
    """push_method: how the scenario's pushes reach the robot, "rc3dPush"
    (simserver-lite's impulse) or "ball" (a ball thrown with the trainer's (ball
    ..)); None = rc3dPush if the server sends rc3dGT, else ball."""
    scn = load_scenario(build, name)
    if robot_type is not None:
        scn["robot_type"] = robot_type
    out_dir = os.path.join(results_root, scn["name"])
    os.makedirs(out_dir, exist_ok=True)
    agent_exe = tool(build, "agent", "rc3d-agent")
    server_proc, server_cmd = None, None
    if server:
        host, _, port = server.rpartition(":")
        if not host or not port.isdigit():
            raise RunnerError(f"--server {server}: expected HOST:PORT")
        agent_port = int(port)
        mon_port = monitor_port or 3200
    else:
        host = "127.0.0.1"
        server_proc, agent_port, mon_port, server_cmd = start_server(build, out_dir, seed,
                                                                     vision_ground_truth)
    log = lambda s: None if quiet else print(s, flush=True)
    log(f"==> {scn['name']}: {scn['description']}")
    monitor = None
    agent = None
    wall0 = time.time()
    try:
        monitor = Monitor(host, mon_port, track_scene=track_scene)
        monitor.key = ("left", 1)
        monitor.send("(rc3dGroundTruth on)")
        pushes = None
        if scn.get("pushes"):
            # simserver-lite (it sends rc3dGT) takes rc3dPush, any other server a ball;
            # against --server that is known once the game runs, at the first push.
            method = push_method or ("rc3dPush" if not server else None)
            pushes = monitor.pushes = PushSender(
                scn["pushes"], method, monitor.send,
                detect=lambda: "rc3dPush" if monitor.gt_messages else "ball")
            log(f"    {len(scn['pushes'])} push(es) by {method or 'rc3dPush or ball'}")
        # Against a running server the reset is said even with --quiet.
        reset_game(monitor, (lambda text: print(text, flush=True)) if server else log)
        agent_csv = os.path.join(out_dir, "agent.csv")
        summary_path = os.path.join(out_dir, "agent_summary.json")
        for p in (agent_csv, summary_path):
            if os.path.exists(p):
                os.remove(p)
        agent_cmd = [agent_exe, "--host", host, "--port", str(agent_port), "--sync",
                     "--team", "rc3d", "--unum", "1", "--type", str(scn["robot_type"]),
                     "--scenario", scn["source_path"], "--log", agent_csv,
                     "--summary", summary_path, "--quiet",
                     "--preview-gains", os.path.join(out_dir, "preview_gains.csv")]
        if walk_params:
            agent_cmd += ["--walk-params", walk_params]
        if vision_ground_truth:
            agent_cmd += ["--pose-source", "mypos"]
        agent_err = open(os.path.join(out_dir, "agent.log"), "w")
        agent = subprocess.Popen(agent_cmd, stdout=agent_err, stderr=subprocess.STDOUT)
        t_agent = time.time()
        # Kick off once the agent has beamed: its torso is near the start pose.
        sx, sy = scn["start"]["x_m"], scn["start"]["y_m"]
        beamed_at = None
        scene_beamed_wall, scene_beamed_n = None, 0
        kicked = False
        deadline = time.time() + 30
        while not kicked:
            if agent.poll() is not None:
                break
            if time.time() > deadline:
                raise RunnerError("the agent did not appear at its start pose within 30 s")
            s = monitor.latest()
            if s and math.hypot(s[1]["torso"][0] - sx, s[1]["torso"][1] - sy) < 0.3:
                if beamed_at is None:
                    beamed_at = s[0]
                elif s[0] - beamed_at >= 1.0:  # settle after the beam
                    monitor.send("(kickOff Left)", "(playMode PlayOn)")
                    kicked = monitor.kicked_off = True
            elif server and monitor.gt_messages == 0 and \
                    (monitor.messages >= SETTLE_SCENE_SAMPLES or time.time() - t_agent > 2):
                # A real rcssserver3d: no rc3dGT stream. Kick off once the scene graph
                # has shown the torso at the start pose for SETTLE_SCENE_SAMPLES
                # updates (a simulated second: a sync-mode server can run 100 times
                # faster than the wall clock, and the agent's kick-off wait is
                # simulated time) or 1 s of wall time, whichever comes first; after
                # 10 s without it, anyway.
                pose = monitor.latest_scene()
                if pose and math.hypot(pose[2] - sx, pose[3] - sy) < 0.3 and \
                        scene_beamed_wall is None:
                    scene_beamed_wall = time.time()
                    scene_beamed_n = len(monitor.scene_samples)
                if (scene_beamed_wall and (time.time() - scene_beamed_wall >= 1.0 or
                                           len(monitor.scene_samples) - scene_beamed_n >=
                                           SETTLE_SCENE_SAMPLES)) or \
                        time.time() - t_agent > 10:
                    monitor.send("(kickOff Left)", "(playMode PlayOn)")
                    kicked = monitor.kicked_off = True
            time.sleep(0.02)
        last_print, last_t = 0.0, -1e9
        timeout = max(120, 20 * scn["duration_s"])
        while agent.poll() is None:
            if time.time() - wall0 > timeout:
                agent.kill()
                raise RunnerError(f"the agent did not finish within {timeout} s wall time")
            if not quiet and time.time() - last_print > 0.5:
                row = read_csv_tail(agent_csv)
                t = row.get("t_s", 0.0) if row else 0.0
                # A line per 2 s of scenario time (sync mode runs faster than real time),
                # or per 5 s of wall time when it is slow.
                if t - last_t >= 2.0 or time.time() - last_print > 5:
                    last_print, last_t = time.time(), t
                    s = monitor.latest()
                    xyz = s[1]["torso"] if s else (monitor.latest_scene() or [None] * 2)[2:5]
                    pos = f"torso ({xyz[0]:6.2f}, {xyz[1]:6.2f}, {xyz[2]:4.2f}) m" if xyz \
                        else "no ground truth"
                    cmd = (f"cmd ({row['cmd_vx_mps']:.2f}, {row['cmd_vy_mps']:.2f}) m/s "
                           f"{math.degrees(row['cmd_omega_rps']):.0f} deg/s") if row else ""
                    print(f"    t {t:5.1f}/{scn['duration_s']:g} s  {pos}  {cmd}", flush=True)
            time.sleep(0.05)
        agent_rc = agent.returncode
        time.sleep(0.2)
    finally:
        if agent and agent.poll() is None:
            agent.kill()
        if monitor and server:
            try:  # stop a long-lived server's clock until the next run resets it
                monitor.send("(playMode BeforeKickOff)")
                time.sleep(0.1)
            except OSError:
                pass
        if monitor:
            monitor.close()
        if server_proc:
            server_proc.terminate()
            try:
                server_proc.wait(timeout=5)
            except subprocess.TimeoutExpired:
                server_proc.kill()
    wall = time.time() - wall0
    report = make_report(scn, out_dir, build, monitor.samples, monitor.scene_samples, agent_rc,
                         wall, server or server_cmd, walk_params, vision_ground_truth, plots)
    if pushes is not None:
        report["pushes_sent"] = [{"t_s": t, "planned_t_s": p["t_s"], "commands": c}
                                 for t, p, c in pushes.sent]
        report["pushes_not_sent"] = pushes.pending
        with open(os.path.join(out_dir, "report.json"), "w") as f:
            json.dump(report, f, indent=2)
    return report


def truth_rows_of(samples, agent_rows):
    """Ground-truth samples [(t, agent dict)] -> rows in scenario time (t_s since
    PlayOn, from the agent log: t_s = server time - start), up to where the agent's
    scenario stopped; empty when the scenario never started."""
    run_rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    if not samples or not run_rows:
        return []
    t_start = run_rows[0]["server_time_s"] - run_rows[0]["t_s"]
    t_last = run_rows[-1]["t_s"]
    rows = []
    for t, a in samples:
        if t - t_start > t_last + 1e-6:
            continue
        yaw, roll, pitch = torso_angles(a["q"])
        rows.append({"t_s": t - t_start, "torso_x_m": a["torso"][0],
                     "torso_y_m": a["torso"][1], "torso_z_m": a["torso"][2],
                     "yaw_rad": yaw, "roll_rad": roll, "pitch_rad": pitch,
                     "com_x_m": a["com"][0], "com_y_m": a["com"][1], "com_z_m": a["com"][2],
                     "lfoot_x_m": a["lfoot"][0], "lfoot_y_m": a["lfoot"][1],
                     "lfoot_yaw_rad": a["lfoot"][3], "lfoot_contact": a["lfoot"][4],
                     "rfoot_x_m": a["rfoot"][0], "rfoot_y_m": a["rfoot"][1],
                     "rfoot_yaw_rad": a["rfoot"][3], "rfoot_contact": a["rfoot"][4]})
    return rows


def make_report(scn, out_dir, build, samples, scene_samples, agent_rc, wall, server_desc,
                walk_params, vision_ground_truth, plots):
    """The run's files in out_dir (agent.csv, agent_summary.json) and the ground
    truth samples [(t, agent dict)] -> report.json, ground_truth.csv, plots."""
    summary_path = os.path.join(out_dir, "agent_summary.json")
    summary = json.load(open(summary_path)) if os.path.exists(summary_path) else {}
    agent_rows = read_csv(os.path.join(out_dir, "agent.csv"))
    run_rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    truth_rows = truth_rows_of(samples, agent_rows)
    scene_rows = scene_track(scene_samples)
    if scene_rows:
        write_csv(os.path.join(out_dir, "scene_graph.csv"), scene_rows)
    if truth_rows:
        source = "ground truth (simserver-lite rc3dGT stream, torso centre)"
        yaws = unwrap([r["yaw_rad"] for r in truth_rows])
        track = [(r["t_s"], r["torso_x_m"], r["torso_y_m"], y) for r, y in zip(truth_rows, yaws)]
        write_csv(os.path.join(out_dir, "ground_truth.csv"), truth_rows)
    elif scene_rows:
        source = ("the monitor's scene graph (torso transform, game clock; no rc3dGT stream "
                  "from this server)")
        yaws = unwrap([r["yaw_rad"] for r in scene_rows])
        track = [(r["t_s"], r["torso_x_m"], r["torso_y_m"], y) for r, y in zip(scene_rows, yaws)]
    else:
        source = ("the agent's own estimate (odometry/IMU heading): the server sent neither a "
                  "ground truth stream nor a usable scene graph; positions are not measured")
        yaws = unwrap([r["est_yaw_rad"] for r in run_rows])
        track = [(r["t_s"], r["est_x_m"], r["est_y_m"], y) for r, y in zip(run_rows, yaws)]
    metrics = compute_metrics(scn, track, truth_rows, agent_rows, summary, source,
                              scene_rows if not truth_rows else ())
    report = {
        "scenario": scn["name"],
        "description": scn["description"],
        "command": command_text(scn),
        "timeline": scn["timeline"],
        "robot_type": scn["robot_type"],
        "duration_s": round(run_rows[-1]["t_s"], 3) if run_rows else 0.0,
        "scenario_duration_s": scn["duration_s"],
        "completed": bool(summary.get("completed")),
        "agent_exit_code": agent_rc,
        "agent_error": summary.get("error", "no summary written"),
        "motion": summary.get("motion"),
        "walk_params": walk_params or "tuned (walk/config/simserver-lite.yaml, built into rc3d-agent)",
        "think_time_ms": summary.get("think_time_ms"),
        "malformed_messages": summary.get("malformed_messages"),
        "server": server_desc,
        "agent_position_source": ("vision ground truth (mypos/myorien in See)"
                                  if vision_ground_truth else
                                  "the agent's localiser (walk odometry and gyro heading "
                                  "corrected by landmarks and field lines in See)"),
        "wall_time_s": round(wall, 2),
        **metrics,
    }
    report["falls"] = metrics.get("falls", summary.get("falls"))
    with open(os.path.join(out_dir, "report.json"), "w") as f:
        json.dump(report, f, indent=2)
    if plots:
        try:
            import rc3d_plots
            report["plots"] = rc3d_plots.scenario_plots(out_dir, scn, truth_rows, agent_rows, build,
                                                        scene_rows=scene_rows)
            with open(os.path.join(out_dir, "report.json"), "w") as f:
                json.dump(report, f, indent=2)
        except Exception as e:  # plots are a by-product; report why they are missing
            print(f"    plots failed: {e}", file=sys.stderr)
    return report


def read_ground_truth_file(path, key=("left", 1)):
    """rc3d-episode's ground_truth.txt (one rc3dGT message a line) -> [(t, agent dict)],
    the samples the monitor port would have delivered."""
    samples = []
    with open(path) as f:
        for line in f:
            parsed = parse_gt(line.strip())
            if parsed and key in parsed[1]:
                samples.append((parsed[0], parsed[1][key]))
    return samples


def run_episode(name, build, results_root, seed=1, walk_params=None, plots=True, quiet=False,
                kickoff_cycle=None, noise=True, robot_type=None):
    """The scenario in one process (rc3d-episode: simserver-lite's cycle and the same
    agent, no sockets), then the same report as run_scenario()."""
    scn = load_scenario(build, name)
    if robot_type is not None:
        scn["robot_type"] = robot_type
    out_dir = os.path.join(results_root, scn["name"])
    os.makedirs(out_dir, exist_ok=True)
    for f in ("agent.csv", "agent_summary.json", "ground_truth.txt"):
        if os.path.exists(os.path.join(out_dir, f)):
            os.remove(os.path.join(out_dir, f))
    cmd = [tool(build, "optimize", "rc3d-episode"), "--scenario", scn["source_path"],
           "--seed", str(seed), "--type", str(scn["robot_type"]), "--out", out_dir,
           "--noise", "on" if noise else "off"]
    if walk_params:
        cmd += ["--walk-params", walk_params]
    if kickoff_cycle is not None:
        cmd += ["--kickoff-cycle", str(kickoff_cycle)]
    if not quiet:
        print(f"==> {scn['name']}: {scn['description']} (in process)", flush=True)
    wall0 = time.time()
    proc = subprocess.run(cmd, capture_output=True, text=True)
    wall = time.time() - wall0
    with open(os.path.join(out_dir, "agent.log"), "w") as f:
        f.write(proc.stderr)
    try:
        episode = json.loads(proc.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        raise RunnerError(f"rc3d-episode gave no result (exit {proc.returncode}): "
                          f"{proc.stderr.strip()[-500:]}")
    gt_path = os.path.join(out_dir, "ground_truth.txt")
    samples = read_ground_truth_file(gt_path) if os.path.exists(gt_path) else []
    report = make_report(scn, out_dir, build, samples, [], proc.returncode, wall,
                         "in process: " + " ".join(cmd), walk_params, False, plots)
    report["episode"] = episode
    with open(os.path.join(out_dir, "report.json"), "w") as f:
        json.dump(report, f, indent=2)
    return report


PLAY_ON = 3  # monitor play_mode index of PlayOn (protocol.md §9.1)
# Scene-graph updates to wait at the start pose before the kick-off: one simulated
# second at the stock server's monitor step (0.04 s).
SETTLE_SCENE_SAMPLES = 25


def scene_track(samples):
    """Scene-graph samples -> rows with t_s = game time since PlayOn (the game clock
    starts at the kick-off; the first PlayOn sample marks t = 0)."""
    on = [s for s in samples if s[1] == PLAY_ON]
    if not on:
        return []
    t0 = on[0][0]
    rows, seen = [], set()
    for gt, mode, x, y, z, yaw, *tilt in samples:
        if gt < t0 or gt in seen:
            continue  # BeforeKickOff (clock frozen) or a repeated time stamp
        seen.add(gt)
        row = {"t_s": gt - t0, "torso_x_m": x, "torso_y_m": y, "torso_z_m": z, "yaw_rad": yaw}
        if tilt and tilt[0] is not None:
            row["tilt_deg"] = tilt[0]
        rows.append(row)
    return rows


def read_csv_tail(path):
    try:
        with open(path, "rb") as f:
            header = f.readline().decode().strip().split(",")
            f.seek(0, 2)
            size = f.tell()
            f.seek(max(0, size - 2048))
            lines = f.read().decode(errors="replace").strip().split("\n")
            parts = lines[-1].split(",")
            if len(parts) != len(header):
                return None
            return csv_row(header, parts)
    except OSError:
        return None


def write_csv(path, rows):
    if not rows:
        return
    keys = list(rows[0].keys())
    with open(path, "w") as f:
        f.write(",".join(keys) + "\n")
        for r in rows:
            f.write(",".join(f"{r[k]:.6f}" if isinstance(r[k], float) else str(r[k])
                             for k in keys) + "\n")


def print_report(r):
    def fmt(k, unit=""):
        return f"{r[k]}{unit}" if k in r and r[k] is not None else "-"
    think = r.get("think_time_ms") or {}
    print(f"    {r['scenario']}: completed={r['completed']} falls={r.get('falls')} "
          f"distance={fmt('distance_m', ' m')} speed={fmt('speed_mps', ' m/s')} "
          f"turn={fmt('turn_dps', ' deg/s')} "
          f"final_error={fmt('final_position_error_m', ' m')} "
          f"think p50/p99/max={think.get('p50', '-')}/{think.get('p99', '-')}/"
          f"{think.get('max', '-')} ms")
    if r.get("agent_exit_code") not in (0, None):
        print(f"    agent exit code {r['agent_exit_code']}: {r.get('agent_error')}")
