"""One scenario over TCP: simserver-lite started here (sync mode, ports the kernel
picks) or a running server (--server), the agent as a process, the monitor port for
the kick-off, the pushes and the ground truth, then the report."""

import math
import os
import subprocess
import time

from rc3d.runner.agent_log import CMD_OMEGA, CMD_VX, CMD_VY
from rc3d.runner.csvio import read_csv_tail
from rc3d.runner.errors import RunnerError
from rc3d.runner.ground_truth import ROBOT
from rc3d.runner.kickoff import KICKOFF_COMMANDS, KickoffRule
from rc3d.runner.monitor import Monitor
from rc3d.runner.processes import load_scenario, start_server, tool
from rc3d.runner.pushes import PushSender
from rc3d.runner.report import make_report, write_report
from rc3d.runner.reset import reset_game

BEAM_TIMEOUT_S = 30  # the agent must appear at its start pose within this
DEFAULT_MONITOR_PORT = 3200


def server_address(server, monitor_port):
    """--server HOST:PORT and --monitor-port -> (host, agent port, monitor port)."""
    host, _, port = server.rpartition(":")
    if not host or not port.isdigit():
        raise RunnerError(f"--server {server}: expected HOST:PORT")
    return host, int(port), monitor_port or DEFAULT_MONITOR_PORT


def agent_command(build, scn, host, port, out_dir, walk_params, vision_ground_truth):
    agent_cmd = [tool(build, "agent", "rc3d-agent"), "--host", host, "--port", str(port),
                 "--sync", "--team", "rc3d", "--unum", "1", "--type", str(scn["robot_type"]),
                 "--scenario", scn["source_path"], "--log", os.path.join(out_dir, "agent.csv"),
                 "--summary", os.path.join(out_dir, "agent_summary.json"), "--quiet",
                 "--preview-gains", os.path.join(out_dir, "preview_gains.csv")]
    if walk_params:
        agent_cmd += ["--walk-params", walk_params]
    if vision_ground_truth:
        agent_cmd += ["--pose-source", "mypos"]
    return agent_cmd


def attach_pushes(monitor, scn, push_method, own_server, log):
    """A PushSender for the scenario's pushes on the monitor, or None without any.
    simserver-lite (it sends rc3dGT) takes rc3dPush, any other server a ball;
    against --server that is known once the game runs, at the first push."""
    if not scn.get("pushes"):
        return None
    method = push_method or ("rc3dPush" if own_server else None)
    monitor.pushes = PushSender(scn["pushes"], method, monitor.send,
                                detect=lambda: "rc3dPush" if monitor.gt_messages else "ball")
    log(f"    {len(scn['pushes'])} push(es) by {method or 'rc3dPush or ball'}")
    return monitor.pushes


def kick_off_when_settled(monitor, agent, rule):
    """Poll until the kick-off rule says so (then send it) or the agent exits."""
    deadline = time.time() + BEAM_TIMEOUT_S
    while agent.poll() is None:
        if time.time() > deadline:
            raise RunnerError("the agent did not appear at its start pose within 30 s")
        if rule.due(monitor):
            monitor.send(*KICKOFF_COMMANDS)
            monitor.kicked_off = True
            return
        time.sleep(0.02)


def progress_line(scn, monitor, row):
    """'t 4.0/30 s  torso (x, y, z) m  cmd (vx, vy) m/s omega deg/s' from the agent's
    last log row and the monitor's last sample."""
    t = row.get("t_s", 0.0) if row else 0.0
    s = monitor.latest()
    xyz = s[1]["torso"] if s else (monitor.latest_scene() or [None] * 2)[2:5]
    pos = f"torso ({xyz[0]:6.2f}, {xyz[1]:6.2f}, {xyz[2]:4.2f}) m" if xyz else "no ground truth"
    cmd = (f"cmd ({row[CMD_VX]:.2f}, {row[CMD_VY]:.2f}) m/s "
           f"{math.degrees(row[CMD_OMEGA]):.0f} deg/s") if row else ""
    return t, f"    t {t:5.1f}/{scn['duration_s']:g} s  {pos}  {cmd}"


def watch_agent(agent, scn, monitor, agent_csv, wall0, quiet):
    """Wait for the agent to finish (bounded by wall time), printing its progress."""
    last_print, last_t = 0.0, -1e9
    timeout = max(120, 20 * scn["duration_s"])
    while agent.poll() is None:
        if time.time() - wall0 > timeout:
            agent.kill()
            raise RunnerError(f"the agent did not finish within {timeout} s wall time")
        if not quiet and time.time() - last_print > 0.5:
            t, line = progress_line(scn, monitor, read_csv_tail(agent_csv))
            # A line per 2 s of scenario time (sync mode runs faster than real time),
            # or per 5 s of wall time when it is slow.
            if t - last_t >= 2.0 or time.time() - last_print > 5:
                last_print, last_t = time.time(), t
                print(line, flush=True)
        time.sleep(0.05)
    return agent.returncode


def shut_down(agent, monitor, long_lived, server_proc):
    if agent and agent.poll() is None:
        agent.kill()
    if monitor and long_lived:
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
    tool(build, "agent", "rc3d-agent")
    server_proc, server_cmd = None, None
    if server:
        host, agent_port, mon_port = server_address(server, monitor_port)
    else:
        host = "127.0.0.1"
        server_proc, agent_port, mon_port, server_cmd = start_server(build, out_dir, seed,
                                                                     vision_ground_truth)
    log = (lambda s: None) if quiet else (lambda s: print(s, flush=True))
    log(f"==> {scn['name']}: {scn['description']}")
    monitor = agent = pushes = None
    wall0 = time.time()
    try:
        monitor = Monitor(host, mon_port, track_scene=track_scene)
        monitor.key = ROBOT
        monitor.send("(rc3dGroundTruth on)")
        pushes = attach_pushes(monitor, scn, push_method, not server, log)
        # Against a running server the reset is said even with --quiet.
        reset_game(monitor, (lambda text: print(text, flush=True)) if server else log)
        agent_csv = os.path.join(out_dir, "agent.csv")
        for p in (agent_csv, os.path.join(out_dir, "agent_summary.json")):
            if os.path.exists(p):
                os.remove(p)
        with open(os.path.join(out_dir, "agent.log"), "w") as agent_err:
            agent = subprocess.Popen(agent_command(build, scn, host, agent_port, out_dir,
                                                   walk_params, vision_ground_truth),
                                     stdout=agent_err, stderr=subprocess.STDOUT)
        rule = KickoffRule(scn, scene_only=bool(server),
                           agent_started_s=time.time())
        kick_off_when_settled(monitor, agent, rule)
        agent_rc = watch_agent(agent, scn, monitor, agent_csv, wall0, quiet)
        time.sleep(0.2)
    finally:
        shut_down(agent, monitor, bool(server), server_proc)
    report = make_report(scn, out_dir, build, monitor.samples, monitor.scene_samples, agent_rc,
                         time.time() - wall0, server or server_cmd, walk_params,
                         vision_ground_truth, plots)
    if pushes is not None:
        report["pushes_sent"] = [{"t_s": t, "planned_t_s": p["t_s"], "commands": c}
                                 for t, p, c in pushes.sent]
        report["pushes_not_sent"] = pushes.pending
        write_report(out_dir, report)
    return report
