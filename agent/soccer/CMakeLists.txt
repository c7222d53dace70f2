# rc3d_soccer: the soccer player (ball model, players seen, radio, team state,
# formation, roles, play modes, skills, the SoccerBehaviour of rc3d-agent --soccer).
add_library(rc3d_soccer
  src/ball_model.cpp
  src/field_players.cpp
  src/radio.cpp
  src/team_state.cpp
  src/formation.cpp
  src/roles.cpp
  src/play_modes.cpp
  src/foul_avoidance.cpp
  src/skills/go_to_pose.cpp
  src/skills/approach_ball.cpp
  src/skills/dribble.cpp
  src/skills/goalie.cpp
  src/skills/shoot.cpp
  src/soccer_behaviour.cpp)
target_include_directories(rc3d_soccer PUBLIC include)
target_link_libraries(rc3d_soccer PUBLIC rc3d_agent rc3d_nao_core Eigen3::Eigen PRIVATE rc3d_flags)
