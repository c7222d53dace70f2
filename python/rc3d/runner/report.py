"""report.json of one run, from the files the run left in its folder (agent.csv,
agent_summary.json) and the ground truth; the one-line summary ./run prints."""

import json
import os
import sys

from rc3d.runner.agent_log import read_agent_log
from rc3d.runner.csvio import write_csv
from rc3d.runner.geometry import unwrap
from rc3d.runner.ground_truth import truth_rows_of
from rc3d.runner.metrics import compute_metrics
from rc3d.runner.scene import scene_track

TUNED_WALK = "tuned (walk/config/simserver-lite.yaml, built into rc3d-agent)"


def command_text(scn):
    """The scenario's timeline in one line: '0s: (0, 0) m/s 0 deg/s; ...'."""
    parts = []
    for e in scn["timeline"]:
        if e["action"] == "go_to_start":
            parts.append(f"{e['t_s']:g}s: go to start")
        else:
            parts.append(f"{e['t_s']:g}s: ({e['vx_mps']:g}, {e['vy_mps']:g}) m/s "
                         f"{e['omega_dps']:g} deg/s")
    return "; ".join(parts)


def write_report(out_dir, report):
    with open(os.path.join(out_dir, "report.json"), "w") as f:
        json.dump(report, f, indent=2)


def position_track(truth_rows, scene_rows, run_rows):
    """Where the positions come from and the track [(t, x, y, yaw unwrapped)]: ground
    truth, else the scene graph, else (no measurement) the agent's own estimate."""
    if truth_rows:
        source = "ground truth (simserver-lite rc3dGT stream, torso centre)"
        rows, x, y, yaw = truth_rows, "torso_x_m", "torso_y_m", "yaw_rad"
    elif scene_rows:
        source = ("the monitor's scene graph (torso transform, game clock; no rc3dGT stream "
                  "from this server)")
        rows, x, y, yaw = scene_rows, "torso_x_m", "torso_y_m", "yaw_rad"
    else:
        source = ("the agent's own estimate (odometry/IMU heading): the server sent neither a "
                  "ground truth stream nor a usable scene graph; positions are not measured")
        rows, x, y, yaw = run_rows, "est_x_m", "est_y_m", "est_yaw_rad"
    yaws = unwrap([r[yaw] for r in rows])
    return source, [(r["t_s"], r[x], r[y], h) for r, h in zip(rows, yaws)]


def make_report(scn, out_dir, build, samples, scene_samples, agent_rc, wall, server_desc,
                walk_params, vision_ground_truth, plots):
    """The run's files in out_dir (agent.csv, agent_summary.json) and the ground
    truth samples [(t, agent dict)] -> report.json, ground_truth.csv, plots."""
    summary_path = os.path.join(out_dir, "agent_summary.json")
    summary = {}
    if os.path.exists(summary_path):
        with open(summary_path) as f:
            summary = json.load(f)
    agent_rows = read_agent_log(os.path.join(out_dir, "agent.csv"))
    run_rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    truth_rows = truth_rows_of(samples, agent_rows)
    scene_rows = scene_track(scene_samples)
    if scene_rows:
        write_csv(os.path.join(out_dir, "scene_graph.csv"), scene_rows)
    if truth_rows:
        write_csv(os.path.join(out_dir, "ground_truth.csv"), truth_rows)
    source, track = position_track(truth_rows, scene_rows, run_rows)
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
        "walk_params": walk_params or TUNED_WALK,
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
    write_report(out_dir, report)
    if plots:
        try:
            from rc3d.runner import plots as figures  # matplotlib only when plotting
            report["plots"] = figures.scenario_plots(out_dir, scn, truth_rows, agent_rows, build,
                                                     scene_rows=scene_rows)
            write_report(out_dir, report)
        except Exception as e:  # plots are a by-product; report why they are missing
            print(f"    plots failed: {e}", file=sys.stderr)
    return report


def print_report(r):
    """The one-line summary of a report, and the agent's error if it failed."""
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
