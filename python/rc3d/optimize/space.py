"""The searched walk parameters: a declared subset per motion, bounded by ParamSpec.

The engine states every parameter's unit and allowed range once (ParamSpec,
`rc3d-walk-csv --dump-params` prints them as `# unit, [lo, hi]: meaning`). A
search range declared here must lie inside that range; it is narrower where the
allowed range is far wider than any walk (a 1 m cart height). CMA-ES works on
[0, 1] per parameter; `to_params` maps back and writes a walk parameter file.
"""

import copy
import re
import subprocess

import yaml

# Searched by every motion: timing, swing shape, CoM model, posture, balance.
COMMON = {
    "planner.step_period_s": (0.12, 0.30),
    "planner.double_support_ratio": (0.0, 0.4),
    "planner.stance_width_extra_m": (-0.01, 0.05),
    "swing.step_height_m": (0.02, 0.09),
    "swing.inner_control_ratio": (0.15, 0.5),
    "preview.com_height_m": (0.17, 0.32),
    "pose.torso_drop_m": (0.03, 0.09),
    "pose.torso_pitch_rad": (-0.1, 0.3),
    "zmp.offset_x_m": (-0.03, 0.03),
    "zmp.offset_inward_m": (-0.02, 0.02),
    "balance.kp_pitch": (0.0, 1.0),
    "balance.kp_roll": (0.0, 1.0),
}

# The walk-vector clamp a motion commands (its top speed is searched too) and the
# step limit that bounds it.
MOTION_KEYS = {
    "forward": {"planner.max_vx_mps": (0.4, 1.2), "planner.max_step_x_m": (0.08, 0.3),
                "planner.max_accel_x_mps2": (0.5, 4.0)},
    "backward": {"planner.max_vx_back_mps": (0.4, 1.1), "planner.min_step_x_m": (-0.3, -0.06),
                 "planner.max_accel_x_mps2": (0.5, 4.0)},
    "side": {"planner.max_vy_mps": (0.25, 0.9), "planner.max_step_y_m": (0.15, 0.5),
             "planner.min_step_y_m": (0.05, 0.14), "planner.max_accel_y_mps2": (0.5, 4.0)},
    "diagonal": {"planner.max_vx_mps": (0.3, 1.0), "planner.max_vy_mps": (0.25, 0.9),
                 "planner.max_step_x_m": (0.08, 0.3), "planner.max_step_y_m": (0.15, 0.5)},
    "turn": {"planner.max_omega_radps": (1.5, 4.5), "planner.max_step_turn_rad": (0.4, 1.5),
             "planner.max_accel_omega_radps2": (2.0, 30.0)},
    "omni": {"planner.max_vx_mps": (0.4, 1.0), "planner.max_vx_back_mps": (0.4, 1.0),
             "planner.max_vy_mps": (0.25, 0.8), "planner.max_omega_radps": (1.5, 4.0),
             "planner.max_step_x_m": (0.08, 0.3), "planner.min_step_x_m": (-0.3, -0.06),
             "planner.max_step_y_m": (0.15, 0.5)},
}

_SPEC = re.compile(r"^\s+(\w+):\s*\S+\s+#\s*[^,\[]*,?\s*\[([^,\]]+),\s*([^\]]+)\]")


class SpaceError(Exception):
    pass


def dump_params(walk_csv_exe):
    """The engine's defaults with every ParamSpec as a comment (`--dump-params`)."""
    return subprocess.run([walk_csv_exe, "--dump-params"], capture_output=True, text=True,
                          check=True).stdout


def param_spec_bounds(dump_text):
    """{"section.key": (lo, hi)} from the ParamSpec comments of dump_params()."""
    bounds, section = {}, None
    for line in dump_text.splitlines():
        if re.match(r"^\w+:\s*$", line):
            section = line.split(":")[0]
            continue
        m = _SPEC.match(line)
        if m and section:
            bounds[f"{section}.{m.group(1)}"] = (float(m.group(2)), float(m.group(3)))
    return bounds


class Space:
    """The searched keys of one motion, their ranges, and the maps to and from [0, 1]."""

    def __init__(self, motion, spec_bounds):
        if motion not in MOTION_KEYS:
            raise SpaceError(f"unknown motion '{motion}' (one of {', '.join(MOTION_KEYS)})")
        self.motion = motion
        self.ranges = dict(COMMON)
        self.ranges.update(MOTION_KEYS[motion])
        for key, (lo, hi) in self.ranges.items():
            if key not in spec_bounds:
                raise SpaceError(f"{key}: not a walk parameter (rc3d-walk-csv --dump-params)")
            slo, shi = spec_bounds[key]
            if lo < slo or hi > shi or lo >= hi:
                raise SpaceError(f"{key}: search range [{lo}, {hi}] outside its ParamSpec "
                                 f"range [{slo}, {shi}]")
        self.keys = list(self.ranges)

    def __len__(self):
        return len(self.keys)

    def decode(self, unit):
        """[0, 1]^n -> {key: value}."""
        return decode(self.ranges, unit)

    def encode(self, values):
        """{key: value} (missing keys: the middle) -> [0, 1]^n, clipped."""
        return encode(self.ranges, values)


def encode(ranges, values):
    """{key: value} -> [0, 1]^n for the ranges {key: (lo, hi)}, in their order, clipped;
    a missing key is the middle of its range."""
    return [min(max((values.get(k, (lo + hi) / 2) - lo) / (hi - lo), 0.0), 1.0)
            for k, (lo, hi) in ranges.items()]


def decode(ranges, unit):
    """[0, 1]^n -> {key: value} for the ranges {key: (lo, hi)}, in their order."""
    return {k: float(lo + min(max(u, 0.0), 1.0) * (hi - lo))
            for (k, (lo, hi)), u in zip(ranges.items(), unit)}


def flatten(tree, prefix=""):
    out = {}
    for k, v in (tree or {}).items():
        key = f"{prefix}{k}"
        if isinstance(v, dict):
            out.update(flatten(v, key + "."))
        else:
            out[key] = v
    return out


def with_values(base_tree, values):
    """A copy of a parameter file tree with `values` ({"section.key": v}) set."""
    tree = copy.deepcopy(base_tree or {})
    for key, v in values.items():
        section, name = key.split(".", 1)
        tree.setdefault(section, {})[name] = v
    return tree


def effective(base_tree, defaults_tree, key):
    """A key's value in a parameter file over the engine defaults."""
    flat = flatten(defaults_tree)
    flat.update(flatten(base_tree))
    return flat.get(key)


def load_tree(path):
    with open(path) as f:
        return yaml.safe_load(f) or {}


def dump_tree(tree, header=""):
    text = yaml.safe_dump(tree, sort_keys=False, default_flow_style=False)
    lines = "".join(f"# {line}\n" if line else "#\n" for line in header.splitlines())
    return lines + text
