description: >
  A ball nobody has touched leaves the field over a touchline, then over a goal line:
  the referee awards nothing and play goes on (it waits for a first touch).
cycles: 250
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, -3.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos 0 9.5 0.042)(vel 0 1.5 0))"]
  - cycle: 100
    trainer: ["(ball (pos 14.5 5 0.042)(vel 1.5 0 0))"]
