description: >
  Team names at init: a 40-character name (the server has no length limit) becomes
  the right team; a third team name is refused, and so is a uniform number already
  taken in its team. The refused agents keep running without a team.
cycles: 100
agents:
  - {name: A1, team: Alpha, unum: 1}
  - {name: B1, team: Team_name_of_forty_characters_0123456789, unum: 1}
  - {name: C1, team: Gamma, unum: 1}
  - {name: A1again, team: Alpha, unum: 1}
timeline:
  - cycle: 0  # the game runs (the monitor's cycles need a running clock), the ball
    # away from the centre, where refused robots land
    trainer: ["(playMode PlayOn)", "(ball (pos 5 5 0.042)(vel 0 0 0))"]
