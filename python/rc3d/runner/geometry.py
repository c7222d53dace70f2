"""Angles and rotations of the measurements: wrapping, unwrapping, RMS, and the
torso's heading and tilt from the world quaternion of simserver-lite's ground truth."""

import math


def wrap_angle(a):
    """An angle in [-pi, pi), rad."""
    return (a + math.pi) % (2 * math.pi) - math.pi


def unwrap(angles):
    """Headings (rad) made continuous: each step taken the short way, so that a turn of
    several revolutions keeps counting past +-pi."""
    out, prev, acc = [], None, 0.0
    for a in angles:
        if prev is not None:
            d = a - prev
            d = (d + math.pi) % (2 * math.pi) - math.pi
            acc += d
        else:
            acc = a
        out.append(acc)
        prev = a
    return out


def rms(values):
    """Root mean square of the values that are not NaN; None when there are none."""
    values = [v for v in values if v == v]
    return math.sqrt(sum(v * v for v in values) / len(values)) if values else None


def quat_rotate(q, v):
    """R v for the unit quaternion q = (w, x, y, z)."""
    w, x, y, z = q
    tx = 2 * (y * v[2] - z * v[1])
    ty = 2 * (z * v[0] - x * v[2])
    tz = 2 * (x * v[1] - y * v[0])
    return (v[0] + w * tx + (y * tz - z * ty), v[1] + w * ty + (z * tx - x * tz),
            v[2] + w * tz + (x * ty - y * tx))


def torso_angles(q):
    """(yaw, roll, pitch) of the torso from its world quaternion, rad; the torso frame
    of nao/include/rc3d/nao/frames.hpp (x right, y forward, z up), yaw 0 = facing field +x."""
    fwd = quat_rotate(q, (0, 1, 0))
    yaw = math.atan2(fwd[1], fwd[0])
    # world up in the torso frame = R^T z: rotate by the conjugate
    up = quat_rotate((q[0], -q[1], -q[2], -q[3]), (0, 0, 1))
    pitch = math.atan2(-up[1], up[2])
    roll = math.atan2(-up[0], up[2])
    return yaw, roll, pitch
