"""The project's Python: the scenario runner, the Table 2 bench, the experiments, the
walk optimizer and simserver-lite's fidelity tools, as one package.

Run from the repository with `PYTHONPATH=python` (./run sets it) and Debian's
/usr/bin/python3:

- `python3 -m rc3d.runner NAME...`            ./run scenario
- `python3 -m rc3d.bench`                     ./run bench
- `python3 -m rc3d.optimize MOTION`           ./run optimize
- `python3 -m rc3d.experiments.push_recovery` ./run experiment push-recovery (get_up, localisation)
- `python3 -m rc3d.fidelity.TOOL`             ./run fidelity TOOL

Shared pieces exist once: `wire` (the 4-byte length framing), `seeds` (the seed
lists of every --seeds option), `paths` (where the repository and the package are).
"""
