# Tests of server are added by its issue.
add_subdirectory(world)
# Tests of rc3d_sim_server (simserver-lite's networking and game layer).
rc3d_add_gtest(sim_server_rules_test
  SOURCES game_rules_test.cpp monitor_format_test.cpp
  LIBS rc3d_sim_server
  LABELS unit)
rc3d_add_gtest(sim_server_protocol_test
  SOURCES server_protocol_test.cpp
  LIBS rc3d_sim_server
  LABELS protocol)
