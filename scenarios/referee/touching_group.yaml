description: >
  A touching group of three (MaxTouchGroupSize 2): L2 and R3 stand side by side, arms
  touching (a group of 2 is allowed); L4 joins at cycle 100 against R3. The newcomer's
  team is not outnumbered in the group, so L4 itself is penalised: a foul Touching and
  a move of 0.4 m away from the group's centre.
cycles: 250
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-8.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-8.0, 3.0, 0]}
  - {name: L4, team: Alpha, unum: 4, beam: [-8.0, -3.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 2
    trainer: ["(agent (team Left)(unum 2)(move -5 0 0.385 -90))",
              "(agent (team Right)(unum 3)(move -5 0.2 0.385 -90))"]
  - cycle: 100
    trainer: ["(agent (team Left)(unum 4)(move -5 0.4 0.385 -90))"]
