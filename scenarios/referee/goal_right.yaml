description: >
  A goal in the right goal: Goal_Left, 1:0, the ball left in the goal for the 3 s
  pause, then at the centre and KickOff_Right.
cycles: 400
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-5.0, 3.0, 0]}  # world (5, -3)
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 20
    trainer: ["(ball (pos 13.5 0.3 0.042)(vel 3 0 0))"]
