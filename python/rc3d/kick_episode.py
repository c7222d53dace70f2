"""One kick, in process: the scenario of a kick episode, rc3d-episode on it, the figures.

The robot is beamed to START, stands, and at KICK_AT_S asks for a kick; the
ball was put at the kick-off where the kick wants it (rc3d-episode
--print-kick-ball: the kick's ball position, robot frame) plus an offset. The
episode runs until the ball has had ROLL_S to stop. From rc3d-episode's JSON line:

- distance: ball travel from where it was placed to where it lay at the end, m;
- direction: of that travel against the robot's heading at the kick-off, deg
  (left positive);
- fell: the ground-truth torso below FALL_TORSO_Z_M at any time after the kick-off;
- time to contact: from the kick request to the ball's first 2 cm, s.

Over TCP against a running server (run_kick_on_server: the stock rcssserver3d
or simserver-lite, --server HOST:PORT), the same kick: the runner's monitor
client kicks off once the robot stands at its start, puts the ball where the
kick wants it from the scene graph's torso pose with the trainer's (ball ..),
and follows the ball and the torso in the scene graph (0.04 s a sample on the
stock server).

Used by ./run experiment kick and ./run optimize kick. Standard library only.
"""
import json
import math
import os
import subprocess
import time

from rc3d.runner.falls import FALL_TORSO_Z_M

START = (-8.0, 0.0, 0.0)  # x, y, heading deg: 23 m to the goal line ahead
KICK_AT_S = 1.0
ROLL_S = 9.0
EPISODE_TIMEOUT_S = 300


class KickEpisodeError(Exception):
    """rc3d-episode could not run the kick (missing binary, bad parameters)."""


def episode_exe(build):
    return os.path.join(build, "optimize", "rc3d-episode")


def kick_ball(build, foot, robot_type=None, kick_params=None, distance_m=None):
    """Where the kick asked to go distance_m (None: the long kick) wants the ball,
    robot frame (forward_m, left_m): a pass and the long kick are different shapes."""
    cmd = [episode_exe(build), "--print-kick-ball", foot]
    if distance_m is not None:
        cmd += ["--kick-distance-m", f"{distance_m:g}"]
    if robot_type is not None:
        cmd += ["--type", str(robot_type)]
    if kick_params:
        cmd += ["--kick-params", kick_params]
    proc = subprocess.run(cmd, capture_output=True, text=True)
    if proc.returncode != 0:
        raise KickEpisodeError(f"{' '.join(cmd)}: {proc.stderr.strip()[-300:]}")
    d = json.loads(proc.stdout)
    return d["forward_m"], d["left_m"]


def scenario_text(foot, ball_m, distance_m=None, direction_deg=0.0, robot_type=None):
    """A kick episode's scenario file."""
    kick = f"foot: {foot}, direction_deg: {direction_deg:g}"
    if distance_m is not None:
        kick += f", distance_m: {distance_m:g}"
    lines = [f"description: \"one kick ({foot} foot) from a stand\"",
             f"start: {{x_m: {START[0]}, y_m: {START[1]}, rot_deg: {START[2]}}}",
             f"duration_s: {KICK_AT_S + ROLL_S:g}",
             f"ball: {{forward_m: {ball_m[0]:.4f}, left_m: {ball_m[1]:.4f}}}"]
    if robot_type is not None:
        lines.append(f"robot_type: {robot_type}")
    lines += ["timeline:", "  - {t_s: 0, action: stop}",
              f"  - {{t_s: {KICK_AT_S:g}, action: kick, kick: {{{kick}}}}}"]
    return "\n".join(lines) + "\n"


def figures(episode):
    """rc3d-episode's JSON line -> the kick's figures (see the module text)."""
    ball = episode.get("ball")
    z = episode.get("min_torso_z_m")
    out = {"fell": z is None or z < FALL_TORSO_Z_M, "min_torso_z_m": z, "distance_m": None,
           "direction_deg": None, "contact_s": None, "rolling_mps": None,
           "forward_m": None, "lateral_m": None,
           "error": episode.get("error", "")}
    if not ball or ball.get("placed_m", [None])[0] is None:
        return out
    (x0, y0), (x1, y1) = ball["placed_m"], ball["final_m"]
    dx, dy = x1 - x0, y1 - y0
    out["distance_m"] = math.hypot(dx, dy)
    heading = ball.get("robot_yaw_rad") or 0.0
    out["forward_m"] = dx * math.cos(heading) + dy * math.sin(heading)
    out["lateral_m"] = -dx * math.sin(heading) + dy * math.cos(heading)
    if out["distance_m"] > 0.05:
        d = math.atan2(dy, dx) - heading
        out["direction_deg"] = math.degrees(math.atan2(math.sin(d), math.cos(d)))
    if ball.get("moved_s") is not None:
        out["contact_s"] = ball["moved_s"] - KICK_AT_S
    out["rolling_mps"] = ball.get("final_speed_mps")
    return out


def run_kick(build, seed, foot="right", distance_m=None, direction_deg=0.0, robot_type=None,
             kick_params=None, ball_offset_m=(0.0, 0.0), scratch=None):
    """One kick episode in process -> figures(); scratch: a folder for the scenario file."""
    ball = kick_ball(build, foot, robot_type, kick_params, distance_m)
    ball = (ball[0] + ball_offset_m[0], ball[1] + ball_offset_m[1])
    path = os.path.join(scratch, f"kick-{foot}-{seed}.yaml")
    with open(path, "w") as f:
        f.write(scenario_text(foot, ball, distance_m, direction_deg, robot_type))
    cmd = [episode_exe(build), "--scenario", path, "--seed", str(seed)]
    if kick_params:
        cmd += ["--kick-params", kick_params]
    proc = subprocess.run(cmd, capture_output=True, text=True, timeout=EPISODE_TIMEOUT_S)
    try:
        episode = json.loads(proc.stdout.strip().splitlines()[-1])
    except (ValueError, IndexError):
        raise KickEpisodeError(f"{' '.join(cmd)} ({proc.returncode}): {proc.stderr[-300:]}")
    if episode.get("exit_code") == 2:
        raise KickEpisodeError(f"{' '.join(cmd)}: {episode.get('error')}")
    out = figures(episode)
    out.update(seed=seed, foot=foot, asked_m=distance_m, wall_s=episode.get("wall_s"))
    return out


BALL_RADIUS_M = 0.042  # SimSpark's soccer ball
MOVED_M = 0.02  # the ball this far from where it was put: contact
PLACED_SEEN_M = 0.005  # the scene shows the ball this close to where it was put: placed


def placed_ball_command(torso, ball_m):
    """(ball (pos ..)(vel 0 0 0)) for the ball at ball_m = (forward, left) of the
    torso pose (x, y, yaw rad), at rest on the ground -> (command, (x, y))."""
    x, y, yaw = torso
    c, s = math.cos(yaw), math.sin(yaw)
    bx, by = x + c * ball_m[0] - s * ball_m[1], y + s * ball_m[0] + c * ball_m[1]
    return f"(ball (pos {bx:.4f} {by:.4f} {BALL_RADIUS_M}) (vel 0 0 0))", (bx, by)


class BallWatch:
    """The ball and torso in the scene graph, sampled by the runner while the agent
    runs: where the ball was put, where it is, when it first moved, the lowest torso.
    Samples count from the first that shows the ball where it was put (the monitor
    port may still send scenes from before the trainer's command)."""

    def __init__(self, placed_xy, yaw_rad):
        self.placed = placed_xy
        self.yaw = yaw_rad
        self.final = placed_xy
        self.moved_s = None
        self.min_torso_z = None
        self.last_time = None
        self.seen_placed = False

    def sample(self, scene):
        ball, torso, t = scene.view.ball(), scene.torso(), scene.game_time_s
        if ball is None or torso is None or t is None or t == self.last_time:
            return
        self.last_time = t
        if not self.seen_placed:
            if math.dist((ball[0], ball[1]), self.placed) > PLACED_SEEN_M:
                return
            self.seen_placed = True
        self.final = (ball[0], ball[1])
        if self.min_torso_z is None or torso[2] < self.min_torso_z:
            self.min_torso_z = torso[2]
        if self.moved_s is None and math.dist(self.final, self.placed) > MOVED_M:
            self.moved_s = t

    def episode(self):
        """In rc3d-episode's JSON terms, for figures()."""
        return {"min_torso_z_m": self.min_torso_z,
                "ball": {"placed_m": list(self.placed), "final_m": list(self.final),
                         "robot_yaw_rad": self.yaw, "moved_s": self.moved_s}}


def run_kick_on_server(build, server, monitor_port, seed, foot="right", distance_m=None,
                       robot_type=None, kick_params=None, ball_offset_m=(0.0, 0.0),
                       scratch=None, log=lambda s: None):
    """One kick episode against a running server -> figures(). The server's game is
    reset first (the runner's reset_game); the agent is rc3d-agent --sync."""
    from rc3d.runner.errors import RunnerError
    from rc3d.runner.ground_truth import ROBOT
    from rc3d.runner.kickoff import KICKOFF_COMMANDS, KickoffRule
    from rc3d.runner.monitor import Monitor
    from rc3d.runner.processes import load_scenario
    from rc3d.runner.reset import reset_game
    from rc3d.runner.sockets import agent_command, server_address, shut_down
    ball = kick_ball(build, foot, robot_type, kick_params, distance_m)
    ball = (ball[0] + ball_offset_m[0], ball[1] + ball_offset_m[1])
    path = os.path.join(scratch, f"kick-{foot}-{seed}.yaml")
    with open(path, "w") as f:
        f.write(scenario_text(foot, ball, distance_m, 0.0, robot_type))
    scn = load_scenario(build, path)
    host, port, mport = server_address(server, monitor_port)
    out_dir = os.path.join(scratch, f"run-{foot}-{seed}")
    os.makedirs(out_dir, exist_ok=True)
    monitor = agent = None
    wall0 = time.time()
    try:
        monitor = Monitor(host, mport, track_scene=True)
        monitor.key = ROBOT
        reset_game(monitor, log)
        cmd = agent_command(build, scn, host, port, out_dir, None, False)
        if kick_params:
            cmd += ["--kick-params", kick_params]
        with open(os.path.join(out_dir, "agent.log"), "w") as agent_log:
            agent = subprocess.Popen(cmd, stdout=agent_log, stderr=subprocess.STDOUT)
        rule = KickoffRule(scn, scene_only=True, agent_started_s=time.time())
        watch = kick_off_with_ball(monitor, agent, rule, ball, KICKOFF_COMMANDS)
        while agent.poll() is None:
            if time.time() - wall0 > EPISODE_TIMEOUT_S:
                raise RunnerError(f"the kick episode took over {EPISODE_TIMEOUT_S} s")
            watch.sample(monitor.scene)
            time.sleep(0.005)
        time.sleep(0.2)
        watch.sample(monitor.scene)
    except RunnerError as e:
        raise KickEpisodeError(f"{server}: {e}")
    finally:
        shut_down(agent, monitor, True, None)
    out = figures(watch.episode())
    out.update(seed=seed, foot=foot, asked_m=distance_m, wall_s=time.time() - wall0)
    return out


def kick_off_with_ball(monitor, agent, rule, ball_m, kickoff_commands, timeout_s=60):
    """Wait for the kick-off rule, then kick off and put the ball in the same
    trainer message -> a BallWatch."""
    from rc3d.runner.errors import RunnerError
    deadline = time.time() + timeout_s
    while agent.poll() is None and time.time() < deadline:
        if rule.due(monitor):
            x, y, _, yaw = monitor.scene.torso()
            command, placed = placed_ball_command((x, y, yaw), ball_m)
            monitor.send(*kickoff_commands, command)
            monitor.kicked_off = True
            return BallWatch(placed, yaw)
        time.sleep(0.01)
    raise RunnerError("the agent did not settle at its start pose")
