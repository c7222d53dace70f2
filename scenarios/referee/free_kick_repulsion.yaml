description: >
  A free kick set by the trainer (free_kick_left) at the ball's last position in
  PlayOn, (-6, 2): after the 1 s pause R3 (an opponent within 2 m) is cleared to
  x = -6 + 2.5 and L2 (the kicking team, within 0.5 m) repelled to 0.5 m; nobody
  takes it, so a drop ball follows after 15 s.
cycles: 900
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-6.3, 1.7, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 2
    trainer: ["(ball (pos -6 2 0.042)(vel 0 0 0))",
              "(agent (team Right)(unum 3)(move -5 2.8 0.385 90))"]
  - cycle: 20
    trainer: ["(playMode free_kick_left)"]
