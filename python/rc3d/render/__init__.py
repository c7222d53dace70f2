"""`./run render`: a game, from a game log (the stock sparkmonitor.log format, as
simserver-lite --record writes it) or a live monitor port, drawn top-down with
matplotlib as an MP4 video (ffmpeg) or a PNG sequence.

sources.py reads the messages into snapshots (the monitor stream's own parser,
rc3d.runner.scene), draw.py draws them at a fixed frame rate of the game clock and
writes frames.csv, what each frame says.
"""
