# The soccer player: radio codec, team state, roles, ball filter, skills (unit);
# players on simserver-lite in one process (scenario).
rc3d_add_gtest(soccer_unit_test
  SOURCES radio_test.cpp roles_test.cpp ball_model_test.cpp skills_test.cpp
    foul_avoidance_test.cpp shoot_test.cpp
  LIBS rc3d_soccer
  LABELS unit)
rc3d_add_gtest(soccer_sim_test
  SOURCES in_process_match.cpp soccer_sim_test.cpp
  LIBS rc3d_soccer rc3d_sim_server
  LABELS scenario)
