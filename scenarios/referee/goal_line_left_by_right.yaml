description: >
  The ball over the left team's goal line (x = -15, beside the goal, y > 0), touched
  last by a right-team attacker: goal_kick_left at (-14, 0).
cycles: 300
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-6.0, -4.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-5.0, -3.0, 0]}  # world (5, 3)
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos 4.5 3 0.042)(vel 1.5 0 0))"]
  - cycle: 60
    trainer: ["(ball (pos -14.6 4 0.042)(vel -1.5 0.2 0))"]
