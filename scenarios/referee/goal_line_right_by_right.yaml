description: >
  The ball over the right team's goal line (x = +15, beside the goal), touched last
  by a right-team defender: corner_kick_left, the ball placed at (14.958, 5.483)
  (y > 0 when it went out). R4 stands within 2 m of that spot: after the pause it is
  cleared to y = 5.483 - 2.5 (the spot is too close to the goal line to move it in x).
cycles: 300
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-6.0, -4.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-10.0, -4.0, 0]}  # world (10, 4)
  - {name: R4, team: Beta, unum: 4, beam: [-14.0, -6.0, 0]}  # world (14, 6)
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos 9.5 4 0.042)(vel 1.5 0 0))"]
  - cycle: 60
    trainer: ["(ball (pos 14.6 4 0.042)(vel 1.5 0.2 0))"]
