# Tests of rc3d_sim_referee (simserver-lite's referee): the rand() stream and the clock
# alone (unit), and every rule on scripted World states (sim).
rc3d_add_gtest(sim_referee_unit_test
  SOURCES glibc_rand_test.cpp match_state_test.cpp init_limits_test.cpp
  LIBS rc3d_sim_referee
  LABELS unit)
rc3d_add_gtest(sim_referee_rules_test
  SOURCES play_modes_test.cpp ball_out_test.cpp kick_rules_test.cpp fouls_test.cpp
          contact_fouls_test.cpp pass_mode_test.cpp
  LIBS rc3d_sim_referee
  LABELS sim)
rc3d_add_gtest(sim_referee_server_test
  SOURCES simulation_referee_test.cpp
  LIBS rc3d_sim_server
  LABELS sim)
rc3d_add_gtest(sim_referee_protocol_test
  SOURCES referee_protocol_test.cpp
  LIBS rc3d_sim_server
  LABELS protocol)
