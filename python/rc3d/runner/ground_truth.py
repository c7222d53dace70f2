"""simserver-lite's ground-truth stream (rc3dGT messages on the monitor port, or a
line each in rc3d-episode's ground_truth.txt; simserver-lite/README.md) and the rows
in scenario time that the measurements use."""

import re

from rc3d.runner.geometry import torso_angles

_NUM = r"(-?[0-9.eE+-]+)"
ROBOT = ("left", 1)  # (team side, unum) of the robot every run puts on the field


def parse_gt(msg):
    """One (rc3dGT ...) message -> (t, {(team, unum): dict}), or None if it is none."""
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


def parse_gt_ball(msg):
    """The ball's (x, y) in an (rc3dGT ...) message, or None."""
    m = re.search(r"\(ball " + _NUM + " " + _NUM + " ", msg)
    return (float(m.group(1)), float(m.group(2))) if m else None


def read_ground_truth_file(path, key=ROBOT):
    """rc3d-episode's ground_truth.txt (one rc3dGT message a line) -> [(t, agent dict)],
    the samples the monitor port would have delivered."""
    samples = []
    with open(path) as f:
        for line in f:
            parsed = parse_gt(line.strip())
            if parsed and key in parsed[1]:
                samples.append((parsed[0], parsed[1][key]))
    return samples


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
