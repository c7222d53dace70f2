"""One scenario in process: rc3d-episode runs simserver-lite's cycle and the same
agent with no sockets (the same trajectory as over TCP for the same seed and
kick-off cycle), then the same report as sockets.run_scenario()."""

import json
import os
import subprocess
import time

from rc3d.runner.errors import RunnerError
from rc3d.runner.ground_truth import read_ground_truth_file
from rc3d.runner.processes import load_scenario, tool
from rc3d.runner.report import make_report, write_report

# What a run leaves that the next run into the same folder must not read.
RUN_FILES = ("agent.csv", "agent_summary.json", "ground_truth.txt")


def episode_command(build, scn, out_dir, seed, walk_params, kickoff_cycle, noise):
    cmd = [tool(build, "optimize", "rc3d-episode"), "--scenario", scn["source_path"],
           "--seed", str(seed), "--type", str(scn["robot_type"]), "--out", out_dir,
           "--noise", "on" if noise else "off"]
    if walk_params:
        cmd += ["--walk-params", walk_params]
    if kickoff_cycle is not None:
        cmd += ["--kickoff-cycle", str(kickoff_cycle)]
    return cmd


def run_episode(name, build, results_root, seed=1, walk_params=None, plots=True, quiet=False,
                kickoff_cycle=None, noise=True, robot_type=None):
    """The scenario in one process, its report (results_root/NAME/report.json)."""
    scn = load_scenario(build, name)
    if robot_type is not None:
        scn["robot_type"] = robot_type
    out_dir = os.path.join(results_root, scn["name"])
    os.makedirs(out_dir, exist_ok=True)
    for f in RUN_FILES:
        if os.path.exists(os.path.join(out_dir, f)):
            os.remove(os.path.join(out_dir, f))
    cmd = episode_command(build, scn, out_dir, seed, walk_params, kickoff_cycle, noise)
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
    write_report(out_dir, report)
    return report
