"""Plots of one scenario run (matplotlib, Agg): Figs. 5, 7/8 and 9 of the paper."""

import math
import os

import matplotlib

matplotlib.use("Agg")
import matplotlib.pyplot as plt  # noqa: E402
from matplotlib.patches import Polygon  # noqa: E402

from rc3d.runner.agent_log import has_walk_command  # noqa: E402

FOOT_LENGTH_M = 0.16  # foot box y size (nao-model.md §2)
FOOT_WIDTH_M = 0.08   # foot box x size


def save(fig, out_dir, name):
    """The figure as out_dir/name (110 dpi), closed; its path."""
    path = os.path.join(out_dir, name)
    fig.savefig(path, dpi=110, bbox_inches="tight")
    plt.close(fig)
    return path


def _finite(v):
    return isinstance(v, float) and v == v and not math.isinf(v)


def footprint(x, y, yaw):
    """Corners of a foot box centred at (x, y) whose forward axis points along yaw."""
    c, s = math.cos(yaw), math.sin(yaw)
    pts = []
    for fx, fy in ((0.5, 0.5), (0.5, -0.5), (-0.5, -0.5), (-0.5, 0.5)):
        lx, ly = fx * FOOT_LENGTH_M, fy * FOOT_WIDTH_M  # along forward, along left
        pts.append((x + c * lx - s * ly, y + s * lx + c * ly))
    return pts


def com_path(out_dir, scn, truth):
    if not truth:
        return None
    fig, ax = plt.subplots(figsize=(7, 6))
    run = [r for r in truth if r["t_s"] >= 0]
    ax.plot([r["com_x_m"] for r in run], [r["com_y_m"] for r in run], "b-", lw=1.2,
            label="CoM (ground truth)")
    for side, color in (("lfoot", "tab:green"), ("rfoot", "tab:red")):
        prev, first, last_xy = 1.0, True, None
        for r in run:
            c = r[f"{side}_contact"]
            xy = (r[f"{side}_x_m"], r[f"{side}_y_m"])
            # A footprint per touchdown that moved the foot (contacts flicker while standing).
            if c >= 0.5 and prev < 0.5 and (last_xy is None or math.dist(xy, last_xy) > 0.02):
                ax.add_patch(Polygon(footprint(xy[0], xy[1], r[f"{side}_yaw_rad"]), closed=True,
                                     fill=False, ec=color, lw=0.8,
                                     label=("left" if side == "lfoot" else "right") +
                                     " footprints" if first else None))
                first, last_xy = False, xy
            elif last_xy is None:
                ax.add_patch(Polygon(footprint(xy[0], xy[1], r[f"{side}_yaw_rad"]), closed=True,
                                     fill=False, ec=color, lw=0.8, ls=":"))
                last_xy = xy
            prev = c
    ax.plot(run[0]["com_x_m"], run[0]["com_y_m"], "ko", label="start")
    return save_field_plot(fig, ax, f"{scn['name']}: CoM path and footprints (cf. paper Figs. 7, 8)",
                           out_dir)


def zmp(out_dir, scn, agent_rows):
    rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    have = [r for r in rows if _finite(r.get("zmp_ref_x_m")) and _finite(r.get("zmp_x_m"))]
    fig, axes = plt.subplots(2, 1, figsize=(8, 6), sharex=True)
    if not have:
        for ax in axes:
            ax.text(0.5, 0.5, "no ZMP signals in the agent log (walk engine not running)",
                    ha="center", va="center", transform=ax.transAxes)
    else:
        # The first 5 steps after the first non-zero command (paper Fig. 9: 5 steps).
        moving = [r for r in have if has_walk_command(r)]
        t0 = moving[0]["t_s"] if moving else have[0]["t_s"]
        win = [r for r in have if t0 - 0.1 <= r["t_s"] <= t0 + 1.2]
        t = [r["t_s"] for r in win]
        for ax, axis in zip(axes, ("x", "y")):
            ax.plot(t, [r[f"zmp_ref_{axis}_m"] for r in win], "k--", label="planned ZMP")
            ax.plot(t, [r[f"zmp_{axis}_m"] for r in win], "b-", label="followed ZMP (model)")
            ax.plot(t, [r[f"com_{axis}_m"] for r in win], "g:", label="CoM")
            ax.set_ylabel(f"{axis} (m, walk frame)")
            ax.grid(True, alpha=0.3)
        axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("t since PlayOn (s)")
    axes[0].set_title(f"{scn['name']}: planned vs followed ZMP, first steps (cf. paper Fig. 9)")
    return save(fig, out_dir, "zmp.png")


def attitude(out_dir, scn, truth, agent_rows):
    fig, axes = plt.subplots(2, 1, figsize=(8, 5), sharex=True)
    rows = [r for r in agent_rows if r.get("t_s", 0) > 0]
    for ax, key in zip(axes, ("pitch_rad", "roll_rad")):
        ax.plot([r["t_s"] for r in rows], [math.degrees(r[key]) for r in rows], "b-", lw=0.8,
                label="agent estimate (Mahony filter)")
        if truth:
            tr = [r for r in truth if r["t_s"] > 0]
            ax.plot([r["t_s"] for r in tr], [math.degrees(r[key]) for r in tr], "r--", lw=0.8,
                    label="ground truth")
        ax.set_ylabel(key.replace("_rad", " (deg)"))
        ax.grid(True, alpha=0.3)
    axes[0].legend(fontsize=8)
    axes[-1].set_xlabel("t since PlayOn (s)")
    axes[0].set_title(f"{scn['name']}: trunk attitude")
    return save(fig, out_dir, "trunk_attitude.png")


def preview_gains(out_dir, gains_csv):
    """Fig. 5: the preview gains G_p(i) over the horizon (CSV: i,t_s,gain)."""
    if not gains_csv or not os.path.exists(gains_csv):
        return None
    t, g = [], []
    with open(gains_csv) as f:
        header = f.readline().strip().split(",")
        for line in f:
            parts = dict(zip(header, line.strip().split(",")))
            t.append(float(parts["t_s"]))
            g.append(float(parts["gain"]))
    fig, ax = plt.subplots(figsize=(7, 4))
    ax.plot(t, g, "b-")
    ax.set_xlabel("preview time (s)")
    ax.set_ylabel("G_p")
    ax.set_title("Preview gains (cf. paper Fig. 5)")
    ax.grid(True, alpha=0.3)
    return save(fig, out_dir, "preview_gains.png")


def save_field_plot(fig, ax, title, out_dir):
    """A path on the field, to scale, as com_footprints.png in out_dir; its path."""
    ax.set_aspect("equal", adjustable="datalim")
    ax.set_xlabel("x (m, field)")
    ax.set_ylabel("y (m, field)")
    ax.set_title(title)
    ax.grid(True, alpha=0.3)
    ax.legend(loc="best", fontsize=8)
    return save(fig, out_dir, "com_footprints.png")


def torso_path(out_dir, scn, scene_rows):
    """The CoM/footprint plot's stand-in where there is no rc3dGT ground truth (a
    real rcssserver3d): the torso path from the monitor's scene graph."""
    run = [r for r in scene_rows if r["t_s"] >= 0]
    if not run:
        return None
    fig, ax = plt.subplots(figsize=(7, 6))
    ax.plot([r["torso_x_m"] for r in run], [r["torso_y_m"] for r in run], "b-", lw=1.2,
            label="torso (scene graph; this server sends no CoM or foot contacts)")
    ax.plot(run[0]["torso_x_m"], run[0]["torso_y_m"], "ko", label="start")
    return save_field_plot(fig, ax, f"{scn['name']}: torso path (cf. paper Figs. 7, 8)", out_dir)


def scenario_plots(out_dir, scn, truth, agent_rows, build, scene_rows=()):
    path_plot = com_path(out_dir, scn, truth) if truth else torso_path(out_dir, scn, scene_rows)
    files = [path_plot, zmp(out_dir, scn, agent_rows),
             attitude(out_dir, scn, truth, agent_rows)]
    gains = os.path.join(out_dir, "preview_gains.csv")
    files.append(preview_gains(out_dir, gains))
    return [os.path.basename(f) for f in files if f]


def bench_plot(out_dir, rows):
    """Bar chart: this project vs the paper and other teams (Table 2)."""
    fig, axes = plt.subplots(1, 2, figsize=(11, 4))
    teams = ["this project", "paper", "UT Austin Villa", "RoboCanes", "Bold Hearts",
             "magmaOffenburg"]
    lin = [r for r in rows if r["unit"] == "m/s"]
    turn = [r for r in rows if r["unit"] == "deg/s"]
    for ax, group, unit in ((axes[0], lin, "m/s"), (axes[1], turn, "deg/s")):
        width = 0.8 / len(teams)
        for i, team in enumerate(teams):
            vals = [r["values"].get(team) for r in group]
            xs = [j + i * width for j in range(len(group))]
            ax.bar(xs, [v if v is not None else 0 for v in vals], width, label=team)
            if team == "this project":
                for x, r, v in zip(xs, group, vals):
                    if v is None:  # no figure: the run fell or stopped inside the window
                        ax.text(x, 0.01, "fell" if r.get("falls") else "n/a", rotation=90,
                                ha="center", va="bottom", fontsize=7)
        ax.set_xticks([j + 0.4 - width / 2 for j in range(len(group))])
        ax.set_xticklabels([r.get("motion_name", r["motion"]).replace(" walk", "\nwalk")
                            for r in group], fontsize=8)
        ax.set_ylabel(unit)
        ax.grid(True, axis="y", alpha=0.3)
    axes[0].legend(fontsize=7)
    axes[0].set_title("Table 2: walk speeds")
    axes[1].set_title("Table 2: turn in place")
    return save(fig, out_dir, "table2.png")
