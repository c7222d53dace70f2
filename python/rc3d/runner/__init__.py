"""The scenario runner: a scenario against simserver-lite (or any server) over TCP,
or in process (rc3d-episode); ground truth in, a report out (report.json, CSV, plots).

`python3 -m rc3d.runner NAME...` is ./run scenario. By concern:

- `sockets.run_scenario` / `episode.run_episode`: one run, over TCP or in process
- `processes`: the executables of a build (simserver-lite, rc3d-scenario)
- `monitor`: the monitor port client (trainer commands out, ground truth in)
- `ground_truth`, `scene`: simserver-lite's rc3dGT stream, the stock scene graph
- `kickoff`, `pushes`, `reset`: when the runner kicks off, how it pushes, how it
  resets a long-lived server's game
- `agent_log`: the agent's CSV, by its header names
- `geometry`, `falls`, `metrics`, `localisation`: the measurements
- `report`, `plots`: report.json and the figures
"""
