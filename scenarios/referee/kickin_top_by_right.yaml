description: >
  The ball over the touchline y = +10, touched last by the right team: KickIn_Left at
  the crossing point.
cycles: 400
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-6.0, -4.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-5.0, -3.0, 0]}  # world (5, 3), facing -x
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos 4.5 3 0.042)(vel 1.5 0 0))"]
  - cycle: 60
    trainer: ["(ball (pos 3 9.6 0.042)(vel -0.5 1.5 0))"]
