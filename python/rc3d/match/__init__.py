"""Matches and tournaments on simserver-lite (or any running server).

`python3 -m rc3d.match` is ./run match, `python3 -m rc3d.match.tournament` is ./run
tournament. By concern:

- `match`: one match (server, teams, kick-offs, the game followed to its end)
- `teams`: the command templates of the two teams and their process groups
- `game`: what the monitor port says, kept as a game record (score, goals and
  scorers, play modes, fouls, per-player distance and falls, the ball track)
- `results`: the match's folder (score.json, events.json, CSVs, summary plot)
- `tournament`: N matches on Dask workers and their statistics
- `standin`: a scripted stand-in team for the tests
"""
