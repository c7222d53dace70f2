description: >
  KickIn_Right at (-3, 9.958) with robots near the spot, put there during the 1 s
  pause: L2 (an opponent within 2 m) is cleared to x = -3 - 2.5 after the pause, R3
  (the kicking team, within 0.5 m) repelled once to 0.5 m. Nobody takes the kick: a
  drop ball at the spot after 15 s clears R3 (within 2 m) to x = -3 + 2.5.
cycles: 1000
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)", "(ball (pos -4.5 3 0.042)(vel -1.5 0 0))"]
  - cycle: 60
    trainer: ["(ball (pos -3 9.6 0.042)(vel 0 1.5 0))"]
  - cycle: 80  # during the kick-in pause
    trainer: ["(agent (team Left)(unum 2)(move -2.5 8.8 0.385 -90))",
              "(agent (team Right)(unum 3)(move -3.3 9.65 0.385 90))"]
