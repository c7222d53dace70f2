description: >
  An indirect kick-off (more than 2 agents connected): L2 takes it (the ball rolled
  into it is the first touch, PlayOn), and the ball then goes into the right goal
  without a second touch (a trainer ball move is no touch). The goal does not count:
  goal_kick_right, 0:0.
cycles: 300
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-1.0, 0.5, 0]}
  - {name: L4, team: Alpha, unum: 4, beam: [-6.0, -3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-4.0, 2.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(kickOff Left)"]
  - cycle: 50
    trainer: ["(ball (pos -0.4 0.5 0.042)(vel -1.5 0 0))"]
  - cycle: 120
    trainer: ["(ball (pos 13.5 0.3 0.042)(vel 3 0 0))"]
