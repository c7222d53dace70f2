description: >
  A goal in the left goal: Goal_Right, 0:1, then KickOff_Left.
cycles: 400
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-5.0, 3.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 20
    trainer: ["(ball (pos -13.5 -0.3 0.042)(vel -3 0 0))"]
