"""./run render LOG|HOST:PORT [--out DIR] [--png|--video] [--fps N] [--from S --to S]

Draws a game top-down: an MP4 video (ffmpeg, libx264) or a PNG sequence, one frame
every 1/N s of the game clock, and frames.csv beside it: per frame its file, game
time, the texts it shows (teams, score, clock, half, play mode), the ball's field
position and pixel, the robots drawn and how many are down.
"""

import argparse
import csv
import os
import shutil
import subprocess
import sys

import numpy as np

from rc3d.render import draw
from rc3d.render.sources import (RenderError, Report, live_snapshots, log_snapshots,
                                 parse_source)

CSV_FIELDS = ["frame", "file", "game_time_s", "source", "team_left", "team_right", "score",
              "clock", "half", "play_mode", "ball_x_m", "ball_y_m", "ball_col_px",
              "ball_row_px", "robots", "fallen"]


def parse_args(argv):
    p = argparse.ArgumentParser(prog="./run render", description=__doc__.split("\n\n")[1],
                                formatter_class=argparse.RawDescriptionHelpFormatter)
    p.add_argument("source", metavar="LOG|HOST:PORT",
                   help="a game log (sparkmonitor.log format, as simserver-lite --record "
                        "writes; .gz/.bz2 too) or a live monitor port")
    p.add_argument("--out", help="output folder (default results/render/<log name> or "
                                 "results/render/<host>_<port>)")
    kind = p.add_mutually_exclusive_group()
    kind.add_argument("--png", action="store_true", help="a PNG per frame (frame_NNNNN.png)")
    kind.add_argument("--video", action="store_true", help="game.mp4 (the default)")
    p.add_argument("--fps", type=float, default=5.0,
                   help="frames per second of game clock (default 5, the log's own rate)")
    p.add_argument("--from", dest="t_from", type=float, metavar="S",
                   help="first frame at this game time (default: the source's first)")
    p.add_argument("--to", dest="t_to", type=float, metavar="S",
                   help="last frame at or before this game time (default: the source's "
                        "last; a live source is read until then)")
    args = p.parse_args(argv)
    if not 0 < args.fps <= 100:
        p.error(f"--fps {args.fps:g}: must be in (0, 100]")
    if args.t_from is not None and args.t_from < 0:
        p.error("--from must be >= 0")
    if args.t_from is not None and args.t_to is not None and args.t_to < args.t_from:
        p.error(f"--to {args.t_to:g} is before --from {args.t_from:g}")
    return args


def default_out(kind, where):
    name = (os.path.basename(where).split(".")[0] or "log") if kind == "log" \
        else f"{where[0]}_{where[1]}"
    return os.path.join("results", "render", name)


class VideoSink:
    """Frames into ffmpeg's stdin (raw RGBA) -> H.264 MP4."""

    def __init__(self, path, fps):
        exe = shutil.which("ffmpeg")
        if exe is None:
            raise RenderError("ffmpeg not found: install the Debian package ffmpeg "
                              "(./run installs it as root), or draw PNGs with --png")
        self.path = path
        self.proc = subprocess.Popen(
            [exe, "-y", "-loglevel", "error", "-f", "rawvideo", "-pix_fmt", "rgba", "-s",
             f"{draw.WIDTH_PX}x{draw.HEIGHT_PX}", "-r", f"{fps:g}", "-i", "-", "-c:v",
             "libx264", "-pix_fmt", "yuv420p", "-preset", "veryfast", path],
            stdin=subprocess.PIPE, stderr=subprocess.PIPE)

    def add(self, k, pixels):
        self.proc.stdin.write(pixels.tobytes())
        return ""

    def close(self):
        _, err = self.proc.communicate()
        if self.proc.returncode != 0:
            raise RenderError(f"ffmpeg failed ({self.proc.returncode}): "
                              f"{err.decode(errors='replace').strip()}")


class PngSink:
    def __init__(self, folder):
        self.folder = folder

    def add(self, k, pixels):
        from PIL import Image  # matplotlib's own image library
        name = f"frame_{k:05d}.png"
        # The fastest zlib level: a frame is mostly flat colour, and the default level
        # took longer than drawing it.
        Image.fromarray(np.ascontiguousarray(pixels[:, :, :3])).save(
            os.path.join(self.folder, name), compress_level=1)
        return name

    def close(self):
        pass


def render(args, out):
    kind, where = parse_source(args.source)
    report = Report(args.source)
    if kind == "log":
        snapshots = log_snapshots(where, report)
    else:
        snapshots = live_snapshots(where[0], where[1], report)
        # A line to wait for: whoever starts the game can start it after this.
        print(f"render: connected to the monitor port {where[0]}:{where[1]}",
              file=sys.stderr, flush=True)
    painter, rows, sink = None, [], None
    try:
        for k, t_k, snap in draw.sample(snapshots, args.fps, args.t_from, args.t_to):
            if painter is None:
                painter = draw.FieldPainter()
                sink = PngSink(out) if args.png else VideoSink(os.path.join(out, "game.mp4"),
                                                                args.fps)
            pixels, says = painter.frame(snap)
            row = {"frame": k, "file": sink.add(k, pixels), "game_time_s": f"{t_k:.3f}",
                   "source": snap.where, **says}
            if snap.ball is not None:
                col, line = draw.field_to_pixel(*snap.ball[:2])
                row.update(ball_x_m=f"{snap.ball[0]:.4f}", ball_y_m=f"{snap.ball[1]:.4f}",
                           ball_col_px=f"{col:.1f}", ball_row_px=f"{line:.1f}")
            rows.append(row)
    finally:
        if sink is not None:
            sink.close()
    return rows, report, sink


def main(argv=None):
    args = parse_args(sys.argv[1:] if argv is None else argv)
    try:
        kind, where = parse_source(args.source)
        out = args.out or default_out(kind, where)
        os.makedirs(out, exist_ok=True)
        rows, report, sink = render(args, out)
    except RenderError as e:
        print(f"render: {e}", file=sys.stderr)
        return 2
    for note in report.notes():
        print(f"render: {note}", file=sys.stderr)
    if not rows:
        print(f"render: no frame in the range asked ({report.messages} messages read)",
              file=sys.stderr)
        return 1
    with open(os.path.join(out, "frames.csv"), "w", newline="") as f:
        w = csv.DictWriter(f, fieldnames=CSV_FIELDS)
        w.writeheader()
        w.writerows(rows)
    what = sink.path if isinstance(sink, VideoSink) else os.path.join(out, "frame_*.png")
    print(f"render: {len(rows)} frames, game time {rows[0]['game_time_s']}-"
          f"{rows[-1]['game_time_s']} s at {args.fps:g} fps -> {what} "
          f"(frames.csv beside it)")
    return 0


if __name__ == "__main__":
    sys.exit(main())
