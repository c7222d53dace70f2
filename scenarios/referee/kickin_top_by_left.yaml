description: >
  The ball over the touchline y = +10, touched last by the left team: KickIn_Right.
  After the 1 s pause the ball is placed at the crossing point (its last position on
  the field, y = 9.958) and held there; nobody takes it in the 6 s recorded.
cycles: 400
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0  # the ball rolls into L2's feet: the last touch is the left team's
    trainer: ["(playMode PlayOn)", "(ball (pos -4.5 3 0.042)(vel -1.5 0 0))"]
  - cycle: 60  # a trainer ball move does not change the last toucher
    trainer: ["(ball (pos -3 9.6 0.042)(vel 0.5 1.5 0))"]
