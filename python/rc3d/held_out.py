"""The bench's held-out line: how often each motion falls over many seeds that no
tuning ever used (rc3d/seeds.py HELD_OUT). Every run is in process (rc3d-episode:
the same trajectory as over TCP for the same seed), several at once, and only its
fall count is kept."""

import os
import shutil
import sys
import tempfile
import time
from concurrent.futures import ThreadPoolExecutor

from rc3d import seeds as seed_sets
from rc3d.runner.episode import run_episode
from rc3d.runner.errors import RunnerError


def held_out_seeds(count):
    """The first `count` held-out seeds."""
    if not 0 <= count <= len(seed_sets.HELD_OUT):
        raise ValueError(f"--held-out {count}: between 0 and {len(seed_sets.HELD_OUT)} "
                         "runs per motion")
    return list(seed_sets.HELD_OUT[:count])


def count_falls(name, outcomes):
    """Per-seed outcomes {seed: falls or an error text} -> the motion's line."""
    fell = sorted(s for s, v in outcomes.items() if isinstance(v, int) and v > 0)
    errors = {s: v for s, v in outcomes.items() if not isinstance(v, int)}
    return {"scenario": name, "runs": len(outcomes) - len(errors),
            "falls": sum(v for v in outcomes.values() if isinstance(v, int)),
            "runs_with_falls": len(fell), "fell_seeds": fell,
            "errors": {str(s): e for s, e in sorted(errors.items())}}


def _one_run(build, scenario, seed, walk_params, robot_type, scratch):
    out = tempfile.mkdtemp(prefix=f"seed{seed}-", dir=scratch)
    try:
        report = run_episode(scenario, build, out, seed=seed, walk_params=walk_params,
                             plots=False, quiet=True, robot_type=robot_type)
        if report.get("agent_exit_code") != 0:
            return f"agent exit code {report.get('agent_exit_code')}"
        return int(report.get("falls") or 0)
    except RunnerError as e:
        return str(e)
    finally:
        shutil.rmtree(out, ignore_errors=True)


def run_held_out(build, scenarios, count, walk_params=None, robot_type=None, jobs=None):
    """scenarios: {table name: scenario name or file} -> {table name: count_falls(...)},
    `count` held-out seeds each, `jobs` runs at a time (default: one per core)."""
    seeds = held_out_seeds(count)
    jobs = jobs or os.cpu_count() or 1
    lines = {}
    with tempfile.TemporaryDirectory(prefix="rc3d-held-out-") as scratch, \
            ThreadPoolExecutor(max_workers=jobs) as pool:
        for name, scenario in scenarios.items():
            t0 = time.time()
            futures = {s: pool.submit(_one_run, build, scenario, s, walk_params, robot_type,
                                      scratch) for s in seeds}
            lines[name] = count_falls(name, {s: f.result() for s, f in futures.items()})
            line = lines[name]
            print(f"  held-out {name}: {line['falls']} falls in {line['runs']} runs"
                  + (f" (seeds {line['fell_seeds']})" if line["fell_seeds"] else "")
                  + (f", {len(line['errors'])} runs failed" if line["errors"] else "")
                  + f" [{time.time() - t0:.0f} s]", flush=True)
            for seed, error in line["errors"].items():
                print(f"bench: held-out {name} seed {seed}: {error}", file=sys.stderr)
    return lines


def held_out_text(lines, count, robot_type):
    """The table's held-out line."""
    if not lines:
        return []
    seeds = held_out_seeds(count)
    parts = [f"{name.removeprefix('table2-')} {v['falls']}"
             + (f" ({len(v['errors'])} failed)" if v["errors"] else "")
             for name, v in lines.items()]
    return [f"held-out falls in {count} runs per motion (seeds {seeds[0]}-{seeds[-1]}, "
            f"which no tuning used; in process, robot type {robot_type or 0}): "
            + ", ".join(parts)]
