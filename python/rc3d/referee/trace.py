"""The referee trace of one scenario run (JSON) and the comparison of two traces.

A trace names its scenario and server and repeats the scenario's agents and timeline
(`setup`, not compared: a recording must be remade when its file changes). It holds,
for the scenario's cycles 0 .. cycles-1:
* `init`: what GS announced to each agent after its init ({unum, side}, or null
  when the init was refused);
* `gs`: per agent, the state before cycle 0 (cycle -1) and every change of play
  mode or score its GS showed, with the cycle (the percept made at the end of that
  cycle) and the game time t;
* `monitor`: the same from the monitor stream (play mode, half, score), with the
  cycle each message shows (monitor_log.assign_cycles); `teams`: the team names it
  gave; `fouls`: every (foul ...) it reported, with its cycle;
* `positions`: the ball and every robot's torso centre (monitor scene graph) at
  cycle 0, at every GS change of the first agent and at the start of every foul
  the monitor reports, and `samples` cycles after each
  (from the first monitor message at or after that cycle, whose cycle is kept as
  monitor_cycle and not compared: the monitor part judges the monitor's cycles).

compare() is exact for modes, cycles, scores, halves, announcements and fouls, and
uses TOLERANCES for game times and positions.
"""
from rc3d.referee.monitor_log import play_mode_name

TOLERANCES = {
    "time_s": 0.005,  # GS prints t with 2 decimals, the monitor 6 significant digits
    "position_m": 0.03,  # monitor transforms are re-sent only after a 0.005 change
}
PARTS = {"gs": ("init", "gs"), "monitor": ("monitor", "teams", "fouls"),
         "positions": ("positions",)}
TIME_KEYS = ("t", "time")
POSITION_KEYS = ("ball", "robots")
NOT_COMPARED = ("monitor_cycle",)
MONITOR_STATE = ("play_mode", "half", "score", "pass_wait")
FOUL_EPISODE_GAP_CYCLES = 4  # a foul reported again within this is the same episode


def _gs_row(cycle, p):
    return {"cycle": cycle, "t": round(p.t, 3), "pm": p.pm, "sl": p.sl, "sr": p.sr}


def gs_changes(rows, cycles):
    """[(cycle, Percept)] -> the state before cycle 0, then each change."""
    before = [r for r in rows if r[0] < 0]
    out = [_gs_row(-1, before[-1][1])] if before else []
    for cycle, p in rows:
        if not 0 <= cycle < cycles:
            continue
        row = _gs_row(cycle, p)
        if not out or any(row[k] != out[-1][k] for k in ("pm", "sl", "sr")):
            out.append(row)
    return out


def _monitor_row(entry, cycle):
    mode = entry.get("play_mode")
    return {"cycle": cycle, "time": entry["time"],
            "play_mode": None if mode is None else play_mode_name(mode),
            "half": entry.get("half"),
            "score": [entry.get("score_left"), entry.get("score_right")],
            "pass_wait": entry.get("pass_wait")}


def monitor_changes(entries, cycles):
    before = [e for e in entries if e["cycle"] < 0]
    out = [_monitor_row(before[-1], -1)] if before else []
    for e in entries:
        if not 0 <= e["cycle"] < cycles:
            continue
        row = _monitor_row(e, e["cycle"])
        if not out or any(row[k] != out[-1][k] for k in MONITOR_STATE):
            out.append(row)
    return out


def positions(entries, change_cycles, samples, cycles):
    out = []
    for at in change_cycles:
        for after in samples:
            if at + after >= cycles:
                continue
            e = next((e for e in entries if e["cycle"] >= at + after), None)
            if e is not None:
                out.append({"at": at, "after": after, "monitor_cycle": e["cycle"],
                            "ball": e["ball"], "robots": e["robots"]})
    return out


def foul_episodes(fouls):
    """The cycles at which a robot's foul of a kind starts being reported (a held
    foul is reported every cycle it lasts)."""
    last, starts = {}, []
    for f in fouls:
        key = (f["type"], f["side"], f["unum"])
        if key not in last or f["cycle"] - last[key] > FOUL_EPISODE_GAP_CYCLES:
            starts.append(f["cycle"])
        last[key] = f["cycle"]
    return starts


def make_trace(record, server):
    """The trace (a JSON-able dict) of a session record (session.Session.run)."""
    scn = record["scenario"]
    n = scn["cycles"]
    entries = record["monitor"]
    gs = {name: gs_changes(rows, n) for name, rows in record["gs"].items()}
    first = gs[scn["agents"][0]["name"]]
    last = entries[-1] if entries else {}
    fouls = [dict(f, cycle=e["cycle"]) for e in entries if 0 <= e["cycle"] < n
             for f in e["fouls"]]
    at = sorted({0} | {r["cycle"] for r in first if r["cycle"] > 0} | set(foul_episodes(fouls)))
    return {
        "scenario": scn["name"], "server": server, "cycles": n, "samples": scn["samples"],
        "setup": {"agents": scn["agents"], "timeline": scn["timeline"]},
        "init": {name: None if a is None else {"unum": a[0], "side": a[1]}
                 for name, a in record["announced"].items()},
        "gs": gs,
        "monitor": monitor_changes(entries, n),
        "teams": [last.get("team_left"), last.get("team_right")],
        "fouls": fouls,
        "positions": positions(entries, at, scn["samples"], n),
    }


def _differ(a, b, path, kind, out):
    """Appends (path, a, b) for each difference; `kind` picks the tolerance."""
    if isinstance(a, dict) and isinstance(b, dict):
        for key in sorted(set(a) | set(b), key=str):
            if key in NOT_COMPARED:
                continue
            if key not in a or key not in b:
                out.append((f"{path}.{key}", a.get(key, "<missing>"), b.get(key, "<missing>")))
                continue
            sub = "time_s" if key in TIME_KEYS else ("position_m" if key in POSITION_KEYS
                                                      else kind)
            _differ(a[key], b[key], f"{path}.{key}", sub, out)
    elif isinstance(a, list) and isinstance(b, list):
        for i, (x, y) in enumerate(zip(a, b)):
            _differ(x, y, f"{path}[{i}]", kind, out)
        if len(a) != len(b):
            n = min(len(a), len(b))  # the first item only one side has
            out.append((f"{path}[{n}] (lengths {len(a)}, {len(b)})",
                        a[n] if n < len(a) else "<missing>", b[n] if n < len(b) else "<missing>"))
    elif isinstance(a, (int, float)) and isinstance(b, (int, float)) and \
            not isinstance(a, bool) and not isinstance(b, bool) and kind in TOLERANCES:
        if abs(a - b) > TOLERANCES[kind]:
            out.append((path, a, b))
    elif a != b:
        out.append((path, a, b))


def compare(expected, got):
    """{part: [(path, expected, got)]} for the parts gs, monitor, positions; a part
    with no difference maps to []."""
    out = {}
    for part, keys in PARTS.items():
        diffs = []
        for key in keys:
            _differ(expected.get(key), got.get(key), key, None, diffs)
        out[part] = diffs
    return out


def describe(diffs, limit=5):
    """Text lines for the first `limit` differences of one part."""
    lines = [f"{path}: recorded {a!r}, this run {b!r}" for path, a, b in diffs[:limit]]
    if len(diffs) > limit:
        lines.append(f"... {len(diffs) - limit} more")
    return lines
