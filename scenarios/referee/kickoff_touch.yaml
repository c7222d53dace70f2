description: >
  The left team's kick-off, taken: a ball rolled into the kicking robot is the first
  touch, so KickOff_Left turns into PlayOn in the cycle of the touch.
cycles: 300
samples: [0, 20]
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-1.0, 0.5, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-4.0, 2.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(kickOff Left)"]
  - cycle: 50
    trainer: ["(ball (pos -0.4 0.5 0.042)(vel -1.5 0 0))"]
