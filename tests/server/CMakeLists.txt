# Tests of simserver-lite: the world (world/), the server layer and the executable.
add_subdirectory(world)
# Tests of rc3d_sim_server (simserver-lite's networking and game layer).
rc3d_add_gtest(sim_server_rules_test
  SOURCES game_rules_test.cpp monitor_format_test.cpp simulation_trainer_test.cpp
          game_log_test.cpp
  LIBS rc3d_sim_server
  LABELS unit)
rc3d_add_gtest(sim_server_protocol_test
  SOURCES server_protocol_test.cpp server_monitor_test.cpp server_robustness_test.cpp
  LIBS rc3d_sim_server
  LABELS protocol)
rc3d_add_gtest(sim_server_executable_test
  SOURCES executable_test.cpp
  LIBS rc3d_sim_server
  LABELS protocol)
target_compile_definitions(sim_server_executable_test PRIVATE
  SIMSERVER_LITE_EXE="$<TARGET_FILE:simserver-lite>")
add_dependencies(sim_server_executable_test simserver-lite)
# End to end: the executable against the real server's captures (tests/data/rcssserver3d).
rc3d_add_gtest(sim_server_capture_test
  SOURCES capture_replay_test.cpp
  LIBS rc3d_sim_server
  LABELS protocol)
target_compile_definitions(sim_server_capture_test PRIVATE
  SIMSERVER_LITE_EXE="$<TARGET_FILE:simserver-lite>")
add_dependencies(sim_server_capture_test simserver-lite)
# World::ball_contacts() (added for the game layer's kick-off touch).
rc3d_add_gtest(sim_server_ball_contacts_test
  SOURCES world_ball_contacts_test.cpp
  LIBS rc3d_sim_world
  LABELS sim)
# The executable against the stock rcssserver3d 0.7.3 recordings
# (tests/data/rcssserver3d-0.7.3), quantity by quantity.
rc3d_add_gtest(sim_server_stock_replay_test
  SOURCES stock_replay_test.cpp
  LIBS rc3d_sim_server
  LABELS protocol)
target_compile_definitions(sim_server_stock_replay_test PRIVATE
  SIMSERVER_LITE_EXE="$<TARGET_FILE:simserver-lite>"
  RC3D_STOCK_DATA_DIR="${PROJECT_SOURCE_DIR}/tests/data/rcssserver3d-0.7.3")
add_dependencies(sim_server_stock_replay_test simserver-lite)
# The fidelity tools (rc3d.fidelity: path, beam_shim over sockets).
rc3d_add_python_test(sim_fidelity_tools_test SCRIPT fidelity_tools_test.py
                     LABELS protocol TIMEOUT 60)
# Two robots at once against the stock server's messages for the same session.
rc3d_add_python_test(sim_two_agents_test SCRIPT two_agents_test.py
                     ARGS $<TARGET_FILE:simserver-lite> LABELS protocol TIMEOUT 120)
