description: >
  A touching group of three (MaxTouchGroupSize 2): the goalie L1 and R3 stand side by
  side, arms touching (a group of 2 is allowed); L2 joins at cycle 100 against R3.
  Whichever robot the referee examines first (its order is random), the penalised one
  is L2: the goalie is never picked, and R3's team is outnumbered in the group. A foul
  Touching, and L2 moved 0.4 m away from the group's centre (then to a safe place).
cycles: 250
agents:
  - {name: L1, team: Alpha, unum: 1, beam: [-8.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-8.0, 3.0, 0]}
  - {name: L2, team: Alpha, unum: 2, beam: [-8.0, -3.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 2
    trainer: ["(agent (team Left)(unum 1)(move -5 0 0.385 -90))",
              "(agent (team Right)(unum 3)(move -5 0.2 0.385 -90))"]
  - cycle: 100
    trainer: ["(agent (team Left)(unum 2)(move -5 0.4 0.385 -90))"]
