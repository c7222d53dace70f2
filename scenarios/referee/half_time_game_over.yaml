description: >
  Halves: (kickOff None) in the first half gives KickOff_Left; (time 299) brings half
  time (BeforeKickOff, half 2, score kept, t 300.01); (kickOff None) in the second half
  gives KickOff_Right; (time 599) ends the game (GameOver, the clock stops); a
  trainer PlayOn after the end does not last: the same cycle's referee update puts
  GameOver back, so GS never shows it.
cycles: 420
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-1.0, 0.5, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-1.0, 0.5, 0]}  # world (1, -0.5)
timeline:
  - cycle: 0
    trainer: ["(kickOff None)"]
  - cycle: 20
    trainer: ["(ball (pos -0.4 0.5 0.042)(vel -1.5 0 0))"]
  - cycle: 60
    trainer: ["(time 299)"]
  - cycle: 200
    trainer: ["(kickOff None)"]
  - cycle: 220
    trainer: ["(ball (pos 2.0 -0.5 0.042)(vel 1.5 0 0))"]  # R3 was cleared to x = 2.5
  - cycle: 260
    trainer: ["(time 599)"]
  - cycle: 360
    trainer: ["(playMode PlayOn)"]
