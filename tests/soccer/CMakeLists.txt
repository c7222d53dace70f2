# The soccer player: radio codec, team state, roles, ball filter, skills (unit);
# players on simserver-lite in one process (scenario); rc3d-dribble, the dribble
# benchmark's episode (./run experiment dribble).
add_library(rc3d_soccer_in_process in_process_match.cpp dribble_episode.cpp)
target_include_directories(rc3d_soccer_in_process PUBLIC .)
target_link_libraries(rc3d_soccer_in_process PUBLIC rc3d_soccer rc3d_sim_server PRIVATE rc3d_flags)

rc3d_add_gtest(soccer_unit_test
  SOURCES radio_test.cpp roles_test.cpp ball_model_test.cpp skills_test.cpp
    foul_avoidance_test.cpp shoot_test.cpp
  LIBS rc3d_soccer
  LABELS unit)
rc3d_add_gtest(soccer_sim_test
  SOURCES soccer_sim_test.cpp
  LIBS rc3d_soccer_in_process
  LABELS scenario)

add_executable(rc3d-dribble dribble_main.cpp)
target_link_libraries(rc3d-dribble PRIVATE rc3d_soccer_in_process rc3d_flags)
