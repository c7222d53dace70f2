description: >
  Charging: L2 stands 0.3 m behind R3, both facing +x, and tips forward on its ankles
  into R3's back, its torso fast (> 0.4 m/s) toward R3 for more than 10 cycles while
  both are upright and the ball far away: a foul Charging on L2 (held in the air for
  25 cycles, then put beside the field).
cycles: 250
samples: [0, 10, 60]  # 10 after the foul: held in the air
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-8.0, 3.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-8.0, -3.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
  - cycle: 2
    trainer: ["(agent (team Left)(unum 2)(move -5 0 0.385 -90))",
              "(agent (team Right)(unum 3)(move -4.7 0 0.385 -90))"]
  - cycle: 80
    agent: L2
    joints: {llj5: 30, rlj5: 30}
