description: >
  Pass mode: R3, far from the ball, asks for it (refused); L2, 0.35 m from the ball
  at rest with no opponent within 1 m, asks at cycle 20: pass_left. R3 put within
  1 m of the ball is repelled to 1.1 m. After 4 s PlayOn; L2's second request soon
  after is refused (3 s retry wait), and a goal by the left team within 10 s of its
  pass mode does not count: goal_kick_right.
cycles: 500
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-4.35, 0.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos -4 0 0.042)(vel 0 0 0))"]
  - cycle: 10
    agent: R3
    commands: ["(pass)"]
  - cycle: 20
    agent: L2
    commands: ["(pass)"]
  - cycle: 40
    trainer: ["(agent (team Right)(unum 3)(move -3.3 0.3 0.385 90))"]
  - cycle: 240
    agent: L2
    commands: ["(pass)"]
  - cycle: 300
    trainer: ["(ball (pos 13.5 0.3 0.042)(vel 3 0 0))"]
