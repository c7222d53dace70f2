"""Seed lists, the one parser behind every --seeds option ('1-5' or '1,3,7'), and
which simserver-lite seeds each use may take.

A seed picks the beam and vision noise of a simserver-lite run. A walk tuned on some
seeds has, in part, learnt those seeds' noise, so its figures there flatter it. The
uses are kept apart:

- TUNING (1-99): the optimiser's candidates (`./run optimize --seeds N` uses 1..N) and
  every choice made by hand after looking at runs (the walk sets' speed caps were set
  on seeds 1-5 and 1-30).
- REMEASURE (101-199): the optimiser's re-measure of its finalists (it picks the
  winner there, so these are tuning too, one step removed).
- BENCH (201-205): the headline table of `./run bench`.
- HELD_OUT (1001-1999): nothing ever tunes on these; `./run bench` counts falls on
  them (its held-out line), and nothing may choose a parameter by them.
"""

import argparse

TUNING = range(1, 100)
REMEASURE = range(101, 200)
BENCH = range(201, 206)
HELD_OUT = range(1001, 2000)


def parse_seeds(text):
    """'1-5' or '1,3,7' (or a mix, '1-3,7') -> [1, 2, 3, 4, 5] / [1, 3, 7]. An argparse
    type: a bad text raises ArgumentTypeError naming it."""
    seeds = []
    for part in str(text).split(","):
        lo, dash, hi = (x.strip() for x in part.partition("-"))
        if not lo.isdigit() or (dash and not hi.isdigit()) or (hi and int(hi) < int(lo)):
            raise argparse.ArgumentTypeError(
                f"seeds {text!r}: expected N, N-M or a comma list of them (N >= 0)")
        seeds += list(range(int(lo), int(hi) + 1)) if dash else [int(lo)]
    return seeds


def seeds_text(seeds):
    """The inverse for printing: [1, 2, 3, 5] -> '1-3,5'."""
    parts, seeds = [], sorted(set(seeds))
    i = 0
    while i < len(seeds):
        j = i
        while j + 1 < len(seeds) and seeds[j + 1] == seeds[j] + 1:
            j += 1
        parts.append(f"{seeds[i]}-{seeds[j]}" if j > i else f"{seeds[i]}")
        i = j + 1
    return ",".join(parts)


def check_within(seeds, allowed, use):
    """Raise ValueError naming the first seed of `seeds` outside `allowed` (a range),
    so that no use wanders into another's seeds."""
    for seed in seeds:
        if seed not in allowed:
            raise ValueError(f"{use} seeds must be within {allowed.start}-{allowed.stop - 1} "
                             f"(seed {seed} is not): the seed sets are kept apart, "
                             "see rc3d/seeds.py")
