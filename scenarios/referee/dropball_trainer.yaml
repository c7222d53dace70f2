description: >
  The trainer's (dropBall) with the ball inside the left penalty area at (-14, 1):
  the ball goes to (-13.2, 3) and PlayOn; L2 (within 2 m, and 2.5 m behind would be
  off the field) is cleared in y to 3 - 2.5, R3 to x = -13.2 + 2.5.
cycles: 150
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-13.5, 1.5, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 2
    trainer: ["(ball (pos -14 1 0.042)(vel 0 0 0))",
              "(agent (team Right)(unum 3)(move -12.5 2.5 0.385 90))"]
  - cycle: 20
    trainer: ["(dropBall)"]
