description: >
  The ball over the left team's goal line (x = -15, beside the goal, y < 0), touched
  last by a left-team defender: corner_kick_right at (-14.958, -5.483).
cycles: 300
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-10.0, -4.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, 4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos -9.5 -4 0.042)(vel -1.5 0 0))"]
  - cycle: 60
    trainer: ["(ball (pos -14.6 -4 0.042)(vel -1.5 -0.2 0))"]
