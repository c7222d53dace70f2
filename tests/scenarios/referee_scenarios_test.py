#!/usr/bin/python3
"""One referee scenario (scenarios/referee/NAME.yaml) on a fresh simserver-lite, its
trace compared part by part (gs, monitor, positions; rc3d.referee.trace) with the
stock rcssserver3d 0.7.3's recording (tests/data/referee-0.7.3/NAME.json).

    referee_scenarios_test.py SIMSERVER_LITE_EXECUTABLE NAME

When the stock server's monitor stream of the scenario is stored too
(tests/data/referee-0.7.3/monitor/NAME.log), a fourth part, counts, compares what
rc3d.referee.counts makes of each server's stream (goals, set pieces, drop balls,
fouls per half).

A part must match, unless referee_expected_failures.txt (next to this file) lists
it: then it must still differ, and the first differences are printed. A listed part
that matches fails the test, so that the list is shortened as simserver-lite's
referee gets there. No stock server is needed.
"""
import json
import os
import sys
import tempfile
import unittest

from rc3d.paths import repo_path
from rc3d.referee.counts import count_lines
from rc3d.referee.run import run_scenario
from rc3d.referee.trace import PARTS, compare, describe

DATA = repo_path("tests", "data", "referee-0.7.3")
STREAMS = os.path.join(DATA, "monitor")
COUNTS_PART = "counts"
ALL_PARTS = (*PARTS, COUNTS_PART)
EXPECTED_FAILURES = os.path.join(os.path.dirname(os.path.abspath(__file__)),
                                 "referee_expected_failures.txt")
EXE = NAME = None


def counts_of(path):
    """{half: {count: n}} of a monitor log, the zero counts left out."""
    with open(path) as f:
        halves = count_lines(f).halves
    return {half: {k: v for k, v in c.items() if v} for half, c in halves.items()}


def compare_counts(expected, got):
    """[(path, expected, got)]: the halves, then each count of each half."""
    diffs = [] if sorted(expected) == sorted(got) else [("counts.halves", sorted(expected),
                                                         sorted(got))]
    for half in sorted(set(expected) | set(got)):
        want, have = expected.get(half, {}), got.get(half, {})
        diffs += [(f"counts[half {half}].{k}", want.get(k, 0), have.get(k, 0))
                  for k in sorted(set(want) | set(have)) if want.get(k, 0) != have.get(k, 0)]
    return diffs


def expected_failures(path=EXPECTED_FAILURES):
    """{(scenario, part): reason} from the list: 'NAME PART reason...' per line."""
    out = {}
    with open(path) as f:
        for number, line in enumerate(f, start=1):
            line = line.split("#", 1)[0].strip()
            if not line:
                continue
            words = line.split(None, 2)
            if len(words) < 3:
                raise ValueError(f"{path}:{number}: expected 'NAME PART reason'")
            out[(words[0], words[1])] = words[2]
    return out


class RefereeScenario(unittest.TestCase):
    def test_trace_against_the_stock_recording(self):
        path = os.path.join(DATA, NAME + ".json")
        self.assertTrue(os.path.exists(path), f"no stock recording {path}")
        with open(path) as f:
            stock = json.load(f)
        stream = os.path.join(STREAMS, NAME + ".log")
        with tempfile.TemporaryDirectory(prefix="rc3d-referee-test-") as tmp:
            log = os.path.join(tmp, NAME + ".log")
            trace = run_scenario(NAME, "lite", lite_exe=EXE, monitor_log=log)
            parts = compare(stock, trace)
            if os.path.exists(stream):
                parts[COUNTS_PART] = compare_counts(counts_of(stream), counts_of(log))
        listed = expected_failures()
        problems = []
        for part, diffs in parts.items():
            reason = listed.get((NAME, part))
            if reason and not diffs:
                problems.append(f"{part}: now matches the stock recording; remove "
                                f"'{NAME} {part}' from {EXPECTED_FAILURES}")
            elif reason:
                print(f"{NAME} {part}: expected failure ({reason}); first differences:")
                for line in describe(diffs, 3):
                    print(f"    {line}")
            elif diffs:
                problems.append(f"{part}: {len(diffs)} difference(s) from the stock "
                                "recording:\n    " + "\n    ".join(describe(diffs)))
            else:
                print(f"{NAME} {part}: same as the stock server")
        if problems:
            self.fail(f"scenario {NAME}:\n" + "\n".join(problems))


if __name__ == "__main__":
    if len(sys.argv) < 3:
        sys.exit("usage: referee_scenarios_test.py SIMSERVER_LITE_EXECUTABLE NAME")
    EXE, NAME = sys.argv.pop(1), sys.argv.pop(1)
    unittest.main()
