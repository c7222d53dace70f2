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

Used by ./run experiment kick and ./run optimize kick. Standard library only.
"""
import json
import math
import os
import subprocess

from rc3d.runner.falls import FALL_TORSO_Z_M

START = (-8.0, 0.0, 0.0)  # x, y, heading deg: 23 m to the goal line ahead
KICK_AT_S = 1.0
ROLL_S = 9.0
EPISODE_TIMEOUT_S = 300


class KickEpisodeError(Exception):
    """rc3d-episode could not run the kick (missing binary, bad parameters)."""


def episode_exe(build):
    return os.path.join(build, "optimize", "rc3d-episode")


def kick_ball(build, foot, robot_type=None, kick_params=None):
    """Where the kick wants the ball, robot frame (forward_m, left_m)."""
    cmd = [episode_exe(build), "--print-kick-ball", foot]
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
    ball = kick_ball(build, foot, robot_type, kick_params)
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
