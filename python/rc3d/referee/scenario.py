"""Referee scenario files (YAML, scenarios/referee/NAME.yaml): what the scripted agents
are and do, and what the trainer sends, cycle by cycle. The format is in
scenarios/referee/README.md; `load()` checks every key and value and names the file,
the place and the reason of the first problem (ScenarioError).

Cycle 0 is the first trainer cycle after the setup (every robot built, initialised,
beamed and settled). The trainer's commands run only on every 2nd cycle on both
servers, so trainer events sit on even cycles; agent events may sit on any cycle.
"""
import os
import re

import yaml

from rc3d.paths import repo_path
from rc3d.runner.scene import parse_sexp

SCENARIO_DIR = repo_path("scenarios", "referee")
TOP_KEYS = {"description": str, "cycles": int, "samples": list, "agents": list,
            "timeline": list}
AGENT_KEYS = {"name": str, "team": str, "unum": int, "type": int, "beam": list,
              "joints": dict}
EVENT_KEYS = {"cycle": int, "trainer": list, "agent": str, "commands": list, "joints": dict}
DEFAULT_SAMPLES = [0, 60]
HINGE_PERCEPTOR = re.compile(r"^(hj[12]|[lr]aj[1-4]|[lr]lj[1-7])$")
MAX_CYCLES = 40000  # 800 s of game time: a whole game with margin


class ScenarioError(Exception):
    """A scenario file that cannot be run, with file, place and reason."""


def scenario_path(name):
    """A bundled name (scenarios/referee/NAME.yaml) or a path to a file."""
    if os.path.sep in name or name.endswith((".yaml", ".yml")):
        return name
    return os.path.join(SCENARIO_DIR, name + ".yaml")


def bundled_names():
    """Every bundled scenario, sorted."""
    return sorted(f[:-5] for f in os.listdir(SCENARIO_DIR) if f.endswith(".yaml"))


def _check_keys(where, data, allowed, required):
    if not isinstance(data, dict):
        raise ScenarioError(f"{where}: expected a mapping, got {type(data).__name__}")
    for key, value in data.items():
        if key not in allowed:
            raise ScenarioError(f"{where}: unknown key '{key}' (allowed: "
                                f"{', '.join(sorted(allowed))})")
        want = allowed[key]
        if not isinstance(value, want) or (want is int and isinstance(value, bool)):
            raise ScenarioError(f"{where}: '{key}' must be a {want.__name__}, got {value!r}")
    for key in required:
        if key not in data:
            raise ScenarioError(f"{where}: missing key '{key}'")


def _check_sexp(where, text):
    if not isinstance(text, str) or not text.startswith("("):
        raise ScenarioError(f"{where}: expected an S-expression string, got {text!r}")
    try:
        parse_sexp(text)
    except ValueError as e:
        raise ScenarioError(f"{where}: {text!r} is not an S-expression ({e})")


def _check_joints(where, joints):
    for name, deg in joints.items():
        if not isinstance(name, str) or not HINGE_PERCEPTOR.match(name):
            raise ScenarioError(f"{where}: joints: '{name}' is not a hinge perceptor name "
                                "(hj1, llj3, ...)")
        if not isinstance(deg, (int, float)) or isinstance(deg, bool):
            raise ScenarioError(f"{where}: joints: {name} must be a number (degrees)")


def _check_agent(where, agent):
    _check_keys(where, agent, AGENT_KEYS, ("name", "team", "unum"))
    agent.setdefault("type", 0)
    if not 0 <= agent["type"] <= 4:
        raise ScenarioError(f"{where}: type {agent['type']} is not a robot type 0-4")
    beam = agent.get("beam")
    if beam is not None and (len(beam) != 3 or not all(
            isinstance(v, (int, float)) and not isinstance(v, bool) for v in beam)):
        raise ScenarioError(f"{where}: beam must be [x, y, rot] (own-team frame, m and deg)")
    _check_joints(where, agent.get("joints", {}))


def _check_event(where, event, names):
    _check_keys(where, event, EVENT_KEYS, ("cycle",))
    if event["cycle"] < 0:
        raise ScenarioError(f"{where}: cycle {event['cycle']} is before cycle 0")
    for i, text in enumerate(event.get("trainer", [])):
        _check_sexp(f"{where}: trainer[{i}]", text)
    if event.get("trainer") and event["cycle"] % 2:
        raise ScenarioError(f"{where}: trainer commands run only on even cycles (the monitor "
                            f"reads every 2nd cycle); cycle {event['cycle']} is odd")
    has_agent_part = "commands" in event or "joints" in event
    if has_agent_part and event.get("agent") not in names:
        raise ScenarioError(f"{where}: 'agent' must name one of the agents "
                            f"({', '.join(names)}), got {event.get('agent')!r}")
    if "agent" in event and not has_agent_part:
        raise ScenarioError(f"{where}: 'agent' without 'commands' or 'joints'")
    for i, text in enumerate(event.get("commands", [])):
        _check_sexp(f"{where}: commands[{i}]", text)
    _check_joints(where, event.get("joints", {}))
    if not ("trainer" in event or has_agent_part):
        raise ScenarioError(f"{where}: an event needs 'trainer', 'commands' or 'joints'")


def validate(data, where):
    """The scenario dict with defaults filled in; ScenarioError on the first problem."""
    _check_keys(where, data, TOP_KEYS, ("description", "cycles", "agents"))
    if not 0 < data["cycles"] <= MAX_CYCLES:
        raise ScenarioError(f"{where}: cycles must be 1-{MAX_CYCLES}, got {data['cycles']}")
    data.setdefault("samples", list(DEFAULT_SAMPLES))
    if not all(isinstance(s, int) and not isinstance(s, bool) and s >= 0
               for s in data["samples"]):
        raise ScenarioError(f"{where}: samples must be cycle offsets >= 0")
    if not data["agents"]:
        raise ScenarioError(f"{where}: agents: at least one agent is needed")
    names = []
    for i, agent in enumerate(data["agents"]):
        _check_agent(f"{where}: agents[{i}]", agent)
        if agent["name"] in names:
            raise ScenarioError(f"{where}: agents[{i}]: name '{agent['name']}' used twice")
        names.append(agent["name"])
    data.setdefault("timeline", [])
    for i, event in enumerate(data["timeline"]):
        _check_event(f"{where}: timeline[{i}]", event, names)
        if event["cycle"] >= data["cycles"]:
            raise ScenarioError(f"{where}: timeline[{i}]: cycle {event['cycle']} is not "
                                f"before the end (cycles: {data['cycles']})")
    return data


def load(name):
    """A scenario by bundled name or path -> dict (with 'name' and 'path' added)."""
    path = scenario_path(name)
    try:
        with open(path) as f:
            data = yaml.safe_load(f)
    except OSError as e:
        raise ScenarioError(f"{path}: cannot read it ({e.strerror}); bundled scenarios: "
                            f"{', '.join(bundled_names())}")
    except yaml.YAMLError as e:
        raise ScenarioError(f"{path}: not valid YAML: {e}")
    data = validate(data, path)
    data["name"] = os.path.splitext(os.path.basename(path))[0]
    data["path"] = path
    return data
