"""A match's results folder (results/match/<id>/):

- score.json: the teams, the score, every goal (side, half, game time, scorer: the
  last player whose foot was at the ball, else the nearest one, with the method), how
  and why the match ended, the commands, wall time;
- events.json: every play-mode change and every foul the monitor stream reported;
- players.csv: per robot the distance walked (m, while the clock ran), the falls and
  their game times, the final pose;
- ball_track.csv and summary.png: the ball's track and the final positions, top down;
- game.log (the server's --record, when it has one) and the video of ./run render
  (when that exists and a video is asked for).
"""

import csv
import importlib.util
import json
import math
import os
import subprocess

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402

from rc3d.paths import repo_path  # noqa: E402
from rc3d.runner.plots import save  # noqa: E402

FIELD_HALF_LENGTH_M, FIELD_HALF_WIDTH_M = 15.0, 10.0  # protocol.md §8
GOAL_HALF_WIDTH_M, GOAL_DEPTH_M = 1.05, 0.6
PENALTY_LENGTH_M, PENALTY_HALF_WIDTH_M = 1.8, 3.0
CENTRE_CIRCLE_M = 2.0
SIDE_COLOURS = {"left": "tab:blue", "right": "tab:red"}
RENDER_TIMEOUT_S = 3600


def summary_of(rec, info):
    """score.json's content from the game record and the match's description."""
    return {**info, "teams": dict(rec.teams), "score": dict(rec.score),
            "goal_difference": rec.score["left"] - rec.score["right"],
            "goals_by_half": goals_by_half(rec.goals), "half_reached": rec.half,
            "last_game_time_s": rec.time_s, "last_play_mode": rec.play_mode,
            "goals": rec.goals, "fouls": fouls_by_side_and_type(rec.fouls),
            "monitor_messages": rec.messages, "ground_truth_messages": rec.gt_messages}


def goals_by_half(goals):
    """{"1": {"left": n, "right": n}, "2": {...}} from the goal list."""
    out = {str(h): {"left": 0, "right": 0} for h in (1, 2)}
    for g in goals:
        out.setdefault(str(g["half"]), {"left": 0, "right": 0})[g["side"]] += 1
    return out


def fouls_by_side_and_type(fouls):
    """{"left": {type: n}, "right": {type: n}} of the monitor's foul records."""
    out = {"left": {}, "right": {}}
    for f in fouls:
        per_side = out.setdefault(str(f["side"]), {})
        per_side[f["type"]] = per_side.get(f["type"], 0) + 1
    return out


def write_all(out_dir, rec, info):
    """Every file of the folder; returns score.json's content."""
    summary = summary_of(rec, info)
    with open(os.path.join(out_dir, "score.json"), "w") as f:
        json.dump(summary, f, indent=2)
    with open(os.path.join(out_dir, "events.json"), "w") as f:
        json.dump({"play_modes": rec.events, "fouls": rec.fouls, "goals": rec.goals}, f,
                  indent=2)
    write_players(os.path.join(out_dir, "players.csv"), rec.players)
    with open(os.path.join(out_dir, "ball_track.csv"), "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["half", "game_time_s", "x_m", "y_m"])
        w.writerows((h, f"{t:.2f}", f"{x:.3f}", f"{y:.3f}") for h, t, x, y in rec.ball_track)
    summary_plot(out_dir, rec, summary)
    return summary


def write_players(path, players):
    with open(path, "w", newline="") as f:
        w = csv.writer(f)
        w.writerow(["side", "unum", "distance_m", "falls", "fall_times_s", "final_x_m",
                    "final_y_m", "final_yaw_deg"])
        for (side, unum), p in sorted(players.items()):
            pose = p.pose or (math.nan, math.nan, math.nan, math.nan)
            w.writerow([side, unum, f"{p.distance_m:.2f}", len(p.falls),
                        " ".join(f"{t:.2f}" for t in p.falls if t is not None),
                        f"{pose[0]:.2f}", f"{pose[1]:.2f}", f"{math.degrees(pose[3]):.0f}"])


def draw_field(ax):
    """The pitch to scale: lines, centre circle, penalty areas, goals (protocol.md §8)."""
    L, W = FIELD_HALF_LENGTH_M, FIELD_HALF_WIDTH_M
    line = dict(fill=False, color="0.4", lw=1)
    ax.add_patch(Rectangle((-L, -W), 2 * L, 2 * W, **line))
    ax.plot([0, 0], [-W, W], color="0.4", lw=1)
    ax.add_patch(Circle((0, 0), CENTRE_CIRCLE_M, **line))
    for sign in (-1, 1):
        x_area = sign * L if sign < 0 else L - PENALTY_LENGTH_M
        ax.add_patch(Rectangle((x_area, -PENALTY_HALF_WIDTH_M), PENALTY_LENGTH_M,
                               2 * PENALTY_HALF_WIDTH_M, **line))
        x_goal = -L - GOAL_DEPTH_M if sign < 0 else L
        ax.add_patch(Rectangle((x_goal, -GOAL_HALF_WIDTH_M), GOAL_DEPTH_M,
                               2 * GOAL_HALF_WIDTH_M, fill=True, color="0.8"))


def summary_plot(out_dir, rec, summary):
    """summary.png: the ball's track (shade = game time), the goals, the final
    positions and headings of every robot, the score in the title."""
    fig, ax = plt.subplots(figsize=(10, 7))
    draw_field(ax)
    if rec.ball_track:
        xs = [b[2] for b in rec.ball_track]
        ys = [b[3] for b in rec.ball_track]
        ax.plot(*track_with_gaps(xs, ys), color="0.6", lw=0.8, zorder=1)
        ax.scatter(xs, ys, c=[b[1] for b in rec.ball_track], cmap="viridis", s=4, zorder=2,
                   label="ball (colour: game time)")
    for (side, unum), p in sorted(rec.players.items()):
        if not p.pose:
            continue
        x, y, _, yaw = p.pose
        ax.plot(x, y, "o", ms=11, color=SIDE_COLOURS.get(side, "k"), zorder=3)
        ax.plot([x, x + 0.6 * math.cos(yaw)], [y, y + 0.6 * math.sin(yaw)], color="k", lw=1)
        ax.text(x, y, str(unum), color="white", ha="center", va="center", fontsize=7,
                zorder=4)
    for g in rec.goals:
        ax.annotate(f"goal {g['side']} {g['time_s']:.0f} s" if g["time_s"] is not None
                    else f"goal {g['side']}", (15 if g["side"] == "left" else -15, 0),
                    fontsize=7)
    t = summary["teams"]
    s = summary["score"]
    ax.set_title(f"{t['left'] or 'left'} {s['left']} : {s['right']} {t['right'] or 'right'}"
                 f"  ({summary['ended']}, half {summary['half_reached']}, "
                 f"t = {summary['last_game_time_s']} s)")
    ax.set_xlim(-16, 16)
    ax.set_ylim(-11, 11)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m, field; left team defends x < 0)")
    ax.set_ylabel("y (m, field)")
    if rec.ball_track:
        ax.legend(loc="upper right", fontsize=8)
    return save(fig, out_dir, "summary.png")


def track_with_gaps(xs, ys, jump_m=2.0):
    """The track's points with a NaN between two samples farther apart than jump_m
    (the ball put back on the centre spot), so the line does not join them."""
    out_x, out_y = [], []
    for i, (x, y) in enumerate(zip(xs, ys)):
        if i and math.hypot(x - xs[i - 1], y - ys[i - 1]) > jump_m:
            out_x.append(math.nan)
            out_y.append(math.nan)
        out_x.append(x)
        out_y.append(y)
    return out_x, out_y


def render_available():
    """Is ./run render there (the rc3d.render package)?"""
    return importlib.util.find_spec("rc3d.render") is not None


def render_video(game_log, out_dir, log):
    """./run render on the game log into out_dir/video; the video's folder, or a
    sentence saying why there is none."""
    if not render_available():
        return "no video: ./run render is not in this tree"
    video_dir = os.path.join(out_dir, "video")
    log(f"    rendering the game log into {video_dir}")
    proc = subprocess.run([repo_path("run"), "render", game_log, "--out", video_dir, "--video"],
                          capture_output=True, text=True, timeout=RENDER_TIMEOUT_S)
    if proc.returncode != 0:
        return f"no video: ./run render failed ({proc.returncode}): {proc.stderr.strip()[-300:]}"
    return video_dir
