description: >
  A kick-off nobody takes: R3, an opponent inside the centre circle, is cleared to
  x = +2.5 at the kick-off; after 15 s a drop ball at the centre (PlayOn), which
  clears L2 (within 2 m of the ball) to x = -2.5.
cycles: 850
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-1.5, 0.5, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-1.5, -0.5, 0]}  # world (1.5, 0.5)
timeline:
  - cycle: 0
    trainer: ["(kickOff Left)"]
