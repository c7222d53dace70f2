"""Top-down pictures of a game: the field and goals, the header (team names, score,
game clock, half, play mode), the ball, every robot in its team's colour with its
number, its heading and a cross when it is down.

The picture has a fixed layout, so a field point has a known pixel
(`field_to_pixel`): PX_PER_M pixels per metre over VIEW_X_M x VIEW_Y_M of field
(centre spot in the middle), under a HEADER_PX band. The field is drawn once; each
frame redraws only what moves (matplotlib's blitting on the Agg canvas), then goes to
a PNG file or to ffmpeg's stdin.
"""

import math

import matplotlib

matplotlib.use("Agg")
from matplotlib.backends.backend_agg import FigureCanvasAgg  # noqa: E402
from matplotlib.figure import Figure  # noqa: E402
from matplotlib.lines import Line2D  # noqa: E402
from matplotlib.patches import Circle, Rectangle  # noqa: E402
import numpy as np  # noqa: E402

from rc3d.runner.falls import FALL_TORSO_Z_M  # noqa: E402

# Layout.
PX_PER_M = 40
VIEW_X_M = 16.5  # half the drawn length: the 15 m half field, the goal depth and a margin
VIEW_Y_M = 11.0  # half the drawn width: the 10 m half field and a margin
HEADER_PX = 80
WIDTH_PX = int(2 * VIEW_X_M * PX_PER_M)  # 1320
FIELD_PX = int(2 * VIEW_Y_M * PX_PER_M)  # 880
HEIGHT_PX = HEADER_PX + FIELD_PX  # 960 (both even, as libx264's yuv420p needs)
DPI = 100

# The field when the stream's header does not say (naosoccersim.rb, protocol.md §8).
FIELD_DEFAULTS = {"FieldLength": 30.0, "FieldWidth": 20.0, "GoalWidth": 2.1,
                  "GoalDepth": 0.6, "FreeKickDistance": 2.0}
PENALTY_LENGTH_M = 1.8  # penalty area depth and width (protocol.md §8)
PENALTY_WIDTH_M = 6.0

# Colours (RGB 0-255 where a test looks for them in the pixels).
BALL_RGB = (255, 140, 0)
TEAM_RGB = {"left": (31, 95, 208), "right": (214, 39, 40)}
GRASS = "#2e7d32"
SURROUND = "#245f27"
HEADER_BG = "#111111"
LINE = "white"

BALL_DRAWN_RADIUS_M = 0.18  # larger than the real 0.042 m, so that it shows
ROBOT_DRAWN_RADIUS_M = 0.30
HEADING_LENGTH_M = 0.55


def field_to_pixel(x_m, y_m):
    """(column, row) of field point (x, y) in a frame, pixels from the top left,
    fractional (the point (0, 0) is the centre of the field part)."""
    return (x_m + VIEW_X_M) * PX_PER_M, HEADER_PX + (VIEW_Y_M - y_m) * PX_PER_M


def _rgb(c):
    return tuple(v / 255.0 for v in c)


def clock_text(t_s):
    """The game clock as mm:ss.ss."""
    t_s = max(0.0, t_s)
    minutes = int(t_s // 60)
    return f"{minutes:02d}:{t_s - 60 * minutes:05.2f}"


def half_text(half):
    return {1: "1st half", 2: "2nd half"}.get(half, f"half {half}")


class FieldPainter:
    """One canvas: the field drawn once, the moving parts drawn per frame."""

    def __init__(self, constants=None):
        self.fig = Figure(figsize=(WIDTH_PX / DPI, HEIGHT_PX / DPI), dpi=DPI,
                          facecolor=HEADER_BG)
        self.canvas = FigureCanvasAgg(self.fig)
        self.ax = self.fig.add_axes((0, 0, 1, FIELD_PX / HEIGHT_PX))
        self.ax.set_xlim(-VIEW_X_M, VIEW_X_M)
        self.ax.set_ylim(-VIEW_Y_M, VIEW_Y_M)
        self.ax.set_axis_off()
        self.ax.add_patch(Rectangle((-VIEW_X_M, -VIEW_Y_M), 2 * VIEW_X_M, 2 * VIEW_Y_M,
                                    color=SURROUND, zorder=0))
        self._draw_field(dict(FIELD_DEFAULTS, **(constants or {})))
        self._make_moving_parts()
        self.canvas.draw()
        self.background = self.canvas.copy_from_bbox(self.fig.bbox)
        self.robot_parts = []  # (disc, number, heading, cross) per robot slot

    def _draw_field(self, c):
        ax, lw = self.ax, 1.5
        hl, hw = c["FieldLength"] / 2, c["FieldWidth"] / 2
        gw, gd = c["GoalWidth"] / 2, c["GoalDepth"]
        ax.add_patch(Rectangle((-hl, -hw), 2 * hl, 2 * hw, facecolor=GRASS, edgecolor=LINE,
                               lw=lw, zorder=1))
        ax.plot([0, 0], [-hw, hw], color=LINE, lw=lw, zorder=2)
        ax.add_patch(Circle((0, 0), c["FreeKickDistance"], fill=False, edgecolor=LINE, lw=lw,
                            zorder=2))
        ax.add_patch(Circle((0, 0), 0.08, color=LINE, zorder=2))
        pw = PENALTY_WIDTH_M / 2
        for side, team in ((-1, "left"), (1, "right")):
            x_line = side * hl
            ax.add_patch(Rectangle((min(x_line, x_line - side * PENALTY_LENGTH_M), -pw),
                                   PENALTY_LENGTH_M, 2 * pw, fill=False, edgecolor=LINE,
                                   lw=lw, zorder=2))
            # The goal behind its line, in the colour of the team that defends it.
            ax.add_patch(Rectangle((min(x_line, x_line + side * gd), -gw), gd, 2 * gw,
                                   facecolor=_rgb(TEAM_RGB[team]) + (0.35,),
                                   edgecolor=LINE, lw=lw, zorder=2))

    def _make_moving_parts(self):
        top = 1 - (HEADER_PX / HEIGHT_PX) * 0.38
        low = 1 - (HEADER_PX / HEIGHT_PX) * 0.80

        def text(x, y, size, color, ha="center", weight="bold"):
            t = self.fig.text(x, y, "", ha=ha, va="center", fontsize=size, color=color,
                              weight=weight, animated=True)
            return t

        self.team_left = text(0.40, top, 20, _rgb(TEAM_RGB["left"]), ha="right")
        self.score = text(0.50, top, 24, "white")
        self.team_right = text(0.60, top, 20, _rgb(TEAM_RGB["right"]), ha="left")
        self.clock = text(0.40, low, 15, "white", ha="right", weight="normal")
        self.half = text(0.50, low, 15, "#bbbbbb", weight="normal")
        self.play_mode = text(0.60, low, 15, "#ffd54f", ha="left")
        self.ball = Circle((0, 0), BALL_DRAWN_RADIUS_M, facecolor=_rgb(BALL_RGB),
                           edgecolor="black", lw=0.8, zorder=6, animated=True)
        self.ax.add_patch(self.ball)

    def _robot_slot(self, i):
        while len(self.robot_parts) <= i:
            disc = Circle((0, 0), ROBOT_DRAWN_RADIUS_M, lw=1.0, edgecolor="black", zorder=4,
                          animated=True)
            self.ax.add_patch(disc)
            number = self.ax.text(0, 0, "", ha="center", va="center", fontsize=8,
                                  color="white", weight="bold", zorder=7, animated=True)
            heading = Line2D([], [], color="white", lw=2.0, zorder=5, animated=True)
            cross = Line2D([], [], color="black", lw=2.5, zorder=8, animated=True)
            self.ax.add_line(heading)
            self.ax.add_line(cross)
            self.robot_parts.append((disc, number, heading, cross))
        return self.robot_parts[i]

    def _draw_robot(self, i, robot):
        disc, number, heading, cross = self._robot_slot(i)
        x, y = robot.x, robot.y
        disc.center = (x, y)
        disc.set_facecolor(_rgb(TEAM_RGB.get(robot.team, (128, 128, 128))))
        number.set_position((x, y))
        number.set_text(str(robot.unum))
        hx = x + HEADING_LENGTH_M * math.cos(robot.yaw)
        hy = y + HEADING_LENGTH_M * math.sin(robot.yaw)
        heading.set_data([x, hx], [y, hy])
        self.ax.draw_artist(heading)
        self.ax.draw_artist(disc)
        self.ax.draw_artist(number)
        if fallen(robot):
            r = ROBOT_DRAWN_RADIUS_M * 1.25
            cross.set_data([x - r, x + r, np.nan, x - r, x + r], [y - r, y + r, np.nan, y + r, y - r])
            self.ax.draw_artist(cross)

    def frame(self, snap):
        """Draws one snapshot; returns (the RGBA pixels, rows x columns x 4, and what
        the frame says: a dict of the texts drawn and the ball's field position)."""
        self.canvas.restore_region(self.background)
        self.team_left.set_text(snap.team_left or "Left")
        self.team_right.set_text(snap.team_right or "Right")
        self.score.set_text(f"{snap.score_left} : {snap.score_right}")
        self.clock.set_text(clock_text(snap.time_s))
        self.half.set_text(half_text(snap.half))
        self.play_mode.set_text(snap.play_mode)
        for t in (self.team_left, self.score, self.team_right, self.clock, self.half,
                  self.play_mode):
            self.fig.draw_artist(t)
        for i, robot in enumerate(snap.robots):
            self._draw_robot(i, robot)
        if snap.ball is not None:
            self.ball.center = snap.ball[:2]
            self.ax.draw_artist(self.ball)
        says = {"team_left": self.team_left.get_text(), "team_right": self.team_right.get_text(),
                "score": self.score.get_text(), "clock": self.clock.get_text(),
                "half": self.half.get_text(), "play_mode": self.play_mode.get_text(),
                "robots": len(snap.robots),
                "fallen": sum(1 for r in snap.robots if fallen(r))}
        return np.asarray(self.canvas.buffer_rgba()), says


def fallen(robot):
    """Down: the torso centre below the referee's not-standing height."""
    return robot.z < FALL_TORSO_Z_M


EPS_S = 1e-3  # the game clock is a float32 on the stock server: 7.11999 for 7.12


def sample(snapshots, fps, t_from=None, t_to=None):
    """(k, t_k, snapshot) for the frames at t_k = t_from + k / fps of the game clock,
    k = 0, 1, ... while t_k <= t_to: each shows the last snapshot at or before t_k.
    t_from defaults to the first snapshot's time, t_to to the last one's; frames before
    the first snapshot are left out. It stops taking snapshots once one is past
    t_to (so a live source stops there)."""
    k, prev = 0, None
    for snap in snapshots:
        if t_from is None:
            t_from = snap.time_s
        while True:
            t_k = t_from + k / fps
            if (t_to is not None and t_k > t_to + EPS_S) or snap.time_s <= t_k + EPS_S:
                break
            if prev is not None:
                yield k, t_k, prev
            k += 1
        if t_to is not None and t_from + k / fps > t_to + EPS_S:
            return
        prev = snap
    if prev is None:
        return
    end = prev.time_s if t_to is None else min(t_to, prev.time_s)
    while t_from + k / fps <= end + EPS_S:
        yield k, t_from + k / fps, prev
        k += 1
