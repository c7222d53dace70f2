description: >
  Illegal defence: the goalie L1, L2 and L3 stand in their own penalty area (3, the
  limit, goalie included); L4 is put in at cycle 100, the 4th robot, and is pushed
  out to the area's nearer side plus 0.4 m (x = -12.8), with a foul IllegalDefence.
cycles: 250
agents:
  - {name: L1, team: Alpha, unum: 1, beam: [-14.5, 0.0, 0]}
  - {name: L2, team: Alpha, unum: 2, beam: [-14.0, -2.0, 0]}
  - {name: L3, team: Alpha, unum: 3, beam: [-14.0, 2.0, 0]}
  - {name: L4, team: Alpha, unum: 4, beam: [-10.0, 0.0, 0]}
  - {name: R5, team: Beta, unum: 5, beam: [-5.0, -5.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 100
    trainer: ["(agent (team Left)(unum 4)(move -13.6 0.5 0.385 -90))"]
