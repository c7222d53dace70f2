description: >
  A robot that lies down too long: L2 falls on its back at cycle 0 and stays there;
  after more than 15 s on the ground (torso below 0.15 m) a foul Incapable: held in
  the air for 25 cycles, then put beside the field at (-0.6 * (7 - 2), -10.5).
cycles: 950
samples: [0, 10, 30, 60]  # 10: held in the air; 30: beside the field
agents:
  - {name: L2, team: Alpha, unum: 2, beam: [-5.0, 2.0, 0]}
  - {name: R3, team: Beta, unum: 3, beam: [-6.0, -4.0, 0]}
timeline:
  - cycle: 0
    trainer: ["(playMode PlayOn)"]
    agent: L2
    joints: {llj5: -45, rlj5: -45, llj3: 30, rlj3: 30}
