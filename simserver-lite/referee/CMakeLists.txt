# rc3d_sim_referee: simserver-lite's referee, the stock rcssserver3d 0.7.3
# SoccerRuleAspect, BallStateAspect and GameStateAspect rule for rule
# (docs/referee.md). It reads and moves the World; one file per concern
# (src/referee_impl.hpp lists them).
add_library(rc3d_sim_referee
  src/glibc_rand.cpp
  src/match_state.cpp
  src/team_registry.cpp
  src/pitch.cpp
  src/referee.cpp
  src/ball_state.cpp
  src/play_modes.cpp
  src/ball_out.cpp
  src/kick_rules.cpp
  src/clearing.cpp
  src/safe_reposition.cpp
  src/fouls.cpp
  src/foul_analysis.cpp
  src/touch_groups.cpp
  src/charging.cpp
  src/self_collision.cpp
  src/pass_mode.cpp)
target_include_directories(rc3d_sim_referee PUBLIC include)
target_link_libraries(rc3d_sim_referee
  PUBLIC rc3d_sim_world rc3d_parser rc3d_nao Eigen3::Eigen
  PRIVATE rc3d_flags)
