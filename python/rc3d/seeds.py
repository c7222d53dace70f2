"""Seed lists, the one parser behind every --seeds option: '1-5' or '1,3,7'."""

import argparse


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
