"""One evaluation, as a Dask task: a parameter file and a seed -> a scored run.

Runs `rc3d-episode` (simserver-lite's cycle and the real agent in one process) in
a scratch folder and scores its ground truth with objectives.py. Needs the
repository built at `build` on the machine that runs it (every Dask worker).
"""

import json
import os
import shutil
import subprocess
import tempfile
import time

from rc3d.optimize import objectives
from rc3d.runner.agent_log import read_agent_log
from rc3d.runner.episode import run_episode
from rc3d.runner.errors import RunnerError
from rc3d.runner.ground_truth import read_ground_truth_file, truth_rows_of

EPISODE_TIMEOUT_S = 300


def worker_name():
    try:
        from distributed import get_worker
        return get_worker().address
    except (ImportError, ValueError):
        return f"local-{os.getpid()}"


def evaluate(task):
    """task: {build, motion, params_yaml, scenario_yaml, windows, seed, robot_type,
    candidate} -> {candidate, seed, score, fell, fell_at_s, speeds, wall_s, worker, error}."""
    t0 = time.time()
    out = {"candidate": task["candidate"], "seed": task["seed"], "worker": worker_name()}
    scratch = tempfile.mkdtemp(prefix="rc3d-opt-")
    try:
        params = os.path.join(scratch, "params.yaml")
        scenario = os.path.join(scratch, "scenario.yaml")
        with open(params, "w") as f:
            f.write(task["params_yaml"])
        with open(scenario, "w") as f:
            f.write(task["scenario_yaml"])
        exe = os.path.join(task["build"], "optimize", "rc3d-episode")
        cmd = [exe, "--scenario", scenario, "--walk-params", params, "--seed",
               str(task["seed"]), "--out", os.path.join(scratch, "run")]
        if task.get("robot_type") is not None:
            cmd += ["--type", str(task["robot_type"])]
        proc = subprocess.run(cmd, capture_output=True, text=True, timeout=EPISODE_TIMEOUT_S)
        try:
            episode = json.loads(proc.stdout.strip().splitlines()[-1])
        except (ValueError, IndexError):
            episode = {"exit_code": proc.returncode, "error": proc.stderr.strip()[-300:]}
        if episode.get("exit_code") == 2:  # a bad parameter file or scenario: not a walk
            out.update(score=None, fell=True, fell_at_s=0.0, done=0.0, speeds={},
                       error=episode.get("error") or proc.stderr.strip()[-300:])
            return out
        samples = read_ground_truth_file(os.path.join(scratch, "run", "ground_truth.txt"))
        agent_rows = read_agent_log(os.path.join(scratch, "run", "agent.csv"))
        truth = truth_rows_of(samples, agent_rows)
        out.update(objectives.score_run(task["motion"], truth, task["windows"]))
        out["error"] = episode.get("error", "")
        out["episode_wall_s"] = episode.get("wall_s")
        out["simulated_s"] = episode.get("simulated_s")
    except subprocess.TimeoutExpired:
        out.update(score=None, fell=True, fell_at_s=0.0, done=0.0, speeds={},
                   error=f"rc3d-episode took longer than {EPISODE_TIMEOUT_S} s")
    except OSError as e:
        # Not the candidate's fault (no binary, a rebuild under way): the run stops
        # with the reason and can be resumed from its last checkpoint.
        out.update(score=None, fell=True, speeds={}, infra_error=f"{cmd[0]}: {e}")
    except RunnerError as e:  # an agent log this package cannot read: not the candidate's
        out.update(score=None, fell=True, speeds={}, infra_error=str(e))
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
    out["wall_s"] = time.time() - t0
    return out


def remeasure(task):
    """task: {build, scenario_yaml, params_yaml, seed, robot_type, name, command} -> the
    scenario runner's report figures (the Table 2 protocol of compute_metrics)."""
    scratch = tempfile.mkdtemp(prefix="rc3d-remeasure-")
    try:
        params = os.path.join(scratch, "params.yaml")
        scenario = os.path.join(scratch, f"{task['name']}.yaml")
        with open(params, "w") as f:
            f.write(task["params_yaml"])
        with open(scenario, "w") as f:
            f.write(task["scenario_yaml"])
        try:
            r = run_episode(scenario, task["build"], scratch, seed=task["seed"],
                            walk_params=params, plots=False, quiet=True,
                            robot_type=task.get("robot_type"))
        except RunnerError as e:
            r = {"agent_error": str(e), "falls": None}
        keep = ("speed_mps", "speed_along_command_mps", "turn_dps", "falls", "completed",
                "agent_error", "trunk_pitch_rms_deg_ground_truth",
                "trunk_roll_rms_deg_ground_truth")
        out = {k: r.get(k) for k in keep}
        out.update(name=task["name"], seed=task["seed"], command=task["command"],
                   worker=worker_name())
        return out
    finally:
        shutil.rmtree(scratch, ignore_errors=True)
