description: >
  The ball over the right team's goal line (x = +15, beside the goal, y < 0), touched
  last by a left-team attacker: goal_kick_right, the ball placed at (14, 0). L3, put
  into the right penalty area, is cleared to x = 13.2 - 2.5 = 10.7 after the pause.
cycles: 300
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, 3.0, 0]}
  - {name: L3, team: Alpha, unum: 3, beam: [-8.0, -3.0, 0]}
  - {name: R4, team: Beta, unum: 4, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos -4.5 3 0.042)(vel -1.5 0 0))"]
  - cycle: 2
    trainer: ["(agent (team Left)(unum 3)(move 14 -2 0.385 -90))"]
  - cycle: 60
    trainer: ["(ball (pos 14.6 -4 0.042)(vel 1.5 -0.2 0))"]
