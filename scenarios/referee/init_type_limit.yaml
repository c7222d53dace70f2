description: >
  The robot-type limits at init: seven robots of type 0 are accepted, the eighth (an
  8th robot of one type, MaxRobotTypeCount 7) is refused: GS never announces its
  unum and side, it falls from (0, 0, 10), the game goes on.
cycles: 100
agents:
  - {name: A1, team: Alpha, unum: 1}
  - {name: A2, team: Alpha, unum: 2}
  - {name: A3, team: Alpha, unum: 3}
  - {name: A4, team: Alpha, unum: 4}
  - {name: A5, team: Alpha, unum: 5}
  - {name: A6, team: Alpha, unum: 6}
  - {name: A7, team: Alpha, unum: 7}
  - {name: A8, team: Alpha, unum: 8}
timeline:
  - cycle: 0  # the game runs (the monitor's cycles need a running clock), the ball
    # away from the centre, where refused robots land
    trainer: ["(playMode PlayOn)", "(ball (pos 5 5 0.042)(vel 0 0 0))"]
