"""The robot's path in a percept log with ground truth in See, and how two logs' paths agree.

    ./run fidelity path REC.txt [GOT.txt] [--walk-from K] [--every N] [--json OUT.json]

A log is one server message per line (a recording of tests/data/rcssserver3d-0.7.3, or
what replay.py received). The stock server's ground truth in See is the camera's: `(mypos
x y z)` is the camera position, `(myorien deg)` the head's heading. The path is that
position, with the torso's heading = myorien - hj1 (the head yaw of the same message's HJ). For one log it prints the path every N messages, the distance walked (the sum
of the horizontal steps between every 8th See, about a gait cycle, from message K on), and how the robot moved in its
own frame (forward, backward, sideways, turning). For two it also prints the end points,
their distance as a share of the distance walked in REC, and whether each ended upright
(torso above 0.25 m) or fallen: what a replay of the held-out recording
(simserver-lite/fidelity/heldout) must keep.
"""
import argparse
import json
import math
import re
import sys

MYPOS = re.compile(r"\(mypos ([-\d.e]+) ([-\d.e]+) ([-\d.e]+)\)")
MYORIEN = re.compile(r"\(myorien ([-\d.e]+)\)")
HEAD_YAW = re.compile(r"\(HJ \(n hj1\) \(ax ([-\d.e]+)\)\)")
TIME = re.compile(r"\(time \(now ([-\d.e]+)\)\)")
PLAY_MODE = re.compile(r"\(pm ([A-Za-z_]+)\)")
UPRIGHT_Z_M = 0.25
STRIDE_SEES = 8  # 8 Sees = 0.48 s, about one gait cycle of the walks recorded


def read_path(path):
    """[(message k, x, y, z, torso heading deg)] for every message with a See pose."""
    out = []
    try:
        with open(path, encoding="utf-8", errors="replace") as f:
            for k, line in enumerate(f, start=1):
                pos, orien, yaw = MYPOS.search(line), MYORIEN.search(line), HEAD_YAW.search(line)
                if pos and orien and yaw:
                    heading = wrap_deg(float(orien.group(1)) - float(yaw.group(1)))
                    out.append((k, *(float(v) for v in pos.groups()), heading))
    except OSError as e:
        raise SystemExit(f"path.py: cannot read {path}: {e.strerror}")
    if not out:
        raise SystemExit(f"path.py: {path} has no (mypos ..)(myorien ..) in any See: "
                         "record with ground truth in See (REF_GROUND_TRUTH=1, --ground-truth-in-see)")
    return out


def wrap_deg(a):
    return (a + 180.0) % 360.0 - 180.0


def motion_summary(samples, walk_from, stride=STRIDE_SEES):
    """Distance walked and the split of the motion into the robot's own directions (m, deg),
    over every `stride`-th See (about a gait cycle, so the camera's sway does not count)."""
    walked = forward = backward = left = right = turned = 0.0
    coarse = samples[::stride] + ([samples[-1]] if (len(samples) - 1) % stride else [])
    for (k0, x0, y0, _, h0), (k1, x1, y1, _, h1) in zip(coarse, coarse[1:]):
        if k0 < walk_from:
            continue
        dx, dy = x1 - x0, y1 - y0
        walked += math.hypot(dx, dy)
        c, s = math.cos(math.radians(h0)), math.sin(math.radians(h0))
        fwd, side = c * dx + s * dy, -s * dx + c * dy
        forward += max(fwd, 0.0)
        backward += max(-fwd, 0.0)
        left += max(side, 0.0)
        right += max(-side, 0.0)
        turned += abs(wrap_deg(h1 - h0))
    falls = sum(1 for a, b in zip(samples, samples[1:])
                if a[0] >= walk_from and a[3] > UPRIGHT_Z_M >= b[3])
    return {"walked_m": walked, "forward_m": forward, "backward_m": backward, "left_m": left,
            "right_m": right, "turned_deg": turned, "falls": falls}


def end_state(samples):
    k, x, y, z, h = samples[-1]
    return {"message": k, "x_m": x, "y_m": y, "z_m": z, "heading_deg": h,
            "upright": z > UPRIGHT_Z_M}


def main():
    ap = argparse.ArgumentParser(description=__doc__,
                                 formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("rec")
    ap.add_argument("got", nargs="?")
    ap.add_argument("--walk-from", type=int, default=1, help="count the distance from message K")
    ap.add_argument("--every", type=int, default=0, help="print the path every N messages")
    ap.add_argument("--json", help="write the figures here")
    a = ap.parse_args()

    rec = read_path(a.rec)
    result = {"rec": {"motion": motion_summary(rec, a.walk_from), "end": end_state(rec)}}
    if a.every:
        for k, x, y, z, h in rec:
            if k % a.every < 3:
                print(f"  {k:5d}  x {x:7.3f}  y {y:7.3f}  z {z:5.3f}  heading {h:7.1f}")
    m = result["rec"]["motion"]
    print(f"{a.rec}: walked {m['walked_m']:.2f} m (forward {m['forward_m']:.2f}, backward "
          f"{m['backward_m']:.2f}, left {m['left_m']:.2f}, right {m['right_m']:.2f}), "
          f"turned {m['turned_deg']:.0f} deg, {m['falls']} falls")
    if a.got:
        got = read_path(a.got)
        result["got"] = {"motion": motion_summary(got, a.walk_from), "end": end_state(got)}
        er, eg = result["rec"]["end"], result["got"]["end"]
        apart = math.hypot(er["x_m"] - eg["x_m"], er["y_m"] - eg["y_m"])
        share = apart / m["walked_m"] if m["walked_m"] > 0 else math.inf
        result["end_apart_m"] = apart
        result["end_apart_share_of_walked"] = share
        result["same_upright"] = er["upright"] == eg["upright"]
        for name, e in (("rec", er), ("got", eg)):
            print(f"  end {name}: message {e['message']}, ({e['x_m']:.3f}, {e['y_m']:.3f}), "
                  f"z {e['z_m']:.3f}, heading {e['heading_deg']:.1f} deg, "
                  f"{'upright' if e['upright'] else 'fallen'}")
        print(f"  end points {apart:.3f} m apart = {100 * share:.1f} % of the distance walked; "
              f"{'same' if result['same_upright'] else 'different'} upright/fallen state")
    if a.json:
        with open(a.json, "w", encoding="utf-8") as f:
            json.dump(result, f, indent=2)
    return 0


if __name__ == "__main__":
    sys.exit(main())
