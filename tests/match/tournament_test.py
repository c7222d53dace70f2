"""The tournament's statistics (rc3d.match.tournament.summarise) on scripted rows:
W/D/L, goals, the mean goal difference per game and per half with its standard error
s/sqrt(n), and a game that did not end normally left out but listed.

    tournament_test.py
"""

import math

from rc3d.match.tournament import summarise


def row(game, h1, h2, ended="game over"):
    """A games.csv row from (for, against) per half."""
    gf, ga = h1[0] + h2[0], h1[1] + h2[1]
    return {"game": game, "goals_for": gf, "goals_against": ga, "goal_difference": gf - ga,
            "result": "W" if gf > ga else "L" if gf < ga else "D",
            "half1_for": h1[0], "half1_against": h1[1], "half2_for": h2[0],
            "half2_against": h2[1], "ended": ended, "message": ""}


def close(a, b):
    return a is not None and abs(a - b) < 1e-12


def main():
    rows = [row(0, (2, 0), (1, 0)), row(1, (0, 0), (1, 0)), row(2, (0, 1), (0, 0)),
            row(3, (5, 0), (0, 0), ended="server went away")]
    s = summarise(rows, halves=2)
    assert (s["wins"], s["draws"], s["losses"]) == (2, 0, 1), s
    assert (s["goals_for"], s["goals_against"]) == (4, 1), s
    # Game differences 3, 1, -1: mean 1, sample standard deviation 2.
    assert close(s["goal_difference_mean"], 1.0), s
    assert close(s["goal_difference_se"], 2.0 / math.sqrt(3)), s
    # Half differences 2, 1, 0, 1, -1, 0: mean 0.5, sample variance 5.5 / 5.
    assert s["halves"] == 6 and close(s["goal_difference_per_half_mean"], 0.5), s
    assert close(s["goal_difference_per_half_se"], math.sqrt(1.1 / 6)), s
    assert s["games_complete"] == 3 and s["incomplete"][0]["game"] == 3, s
    one = summarise([row(0, (1, 0), (0, 0))], halves=1)
    assert one["goal_difference_se"] is None and one["halves"] == 1, one
    print("tournament statistics: OK")


if __name__ == "__main__":
    main()
