# Scenario file format (unit) and agent + simserver-lite end to end (scenario).
rc3d_add_gtest(scenario_file_test
  SOURCES scenario_file_test.cpp
  LIBS rc3d_scenario
  LABELS unit)
# Falls front and back, each followed by the get-up and walking (in process, ~1 s).
rc3d_add_gtest(get_up_episode_test
  SOURCES get_up_episode_test.cpp
  LIBS rc3d_episode
  LABELS scenario)

# End to end over real sockets: rc3d-agent against simserver-lite (or a fake
# server), driven by integration_test.py under /usr/bin/python3 (the tests and
# the runner module need only the standard library).
set(RC3D_INTEGRATION ${CMAKE_CURRENT_SOURCE_DIR}/integration_test.py)
foreach(case bad_scenario unreachable_server server_dies malformed_message scene_graph_capture)
  add_test(NAME scenario_${case}
           COMMAND /usr/bin/python3 ${RC3D_INTEGRATION} ${CMAKE_BINARY_DIR} ${case})
  set_tests_properties(scenario_${case} PROPERTIES LABELS scenario TIMEOUT 120
                       ENVIRONMENT "RC3D_SHARED_DATA_DIR=${RC3D_SHARED_DATA_DIR}")
endforeach()
# The walking cases: agent + simserver-lite through real sockets.
foreach(case walk_forward stop_stands return_to_start scene_graph episode_matches_sockets)
  add_test(NAME scenario_${case}
           COMMAND /usr/bin/python3 ${RC3D_INTEGRATION} ${CMAKE_BINARY_DIR} ${case})
  set_tests_properties(scenario_${case} PROPERTIES LABELS scenario TIMEOUT 300)
endforeach()

# The runner's measurements on synthetic tracks (Python unittest).
add_test(NAME scenario_runner_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/runner_test.py)
set_tests_properties(scenario_runner_test PROPERTIES LABELS unit TIMEOUT 60)

# Runs against a long-lived server (the runner's game reset), and against the
# stock rcssserver3d named by RC3D_RCSSSERVER3D (label real-server; exit 77 =
# skipped with a message when it is not set). server_runs_test.py --help.
set(RC3D_SERVER_RUNS ${CMAKE_CURRENT_SOURCE_DIR}/server_runs_test.py)
add_test(NAME scenario_reset_unit COMMAND /usr/bin/python3 ${RC3D_SERVER_RUNS} ${CMAKE_BINARY_DIR} reset_unit)
set_tests_properties(scenario_reset_unit PROPERTIES LABELS unit TIMEOUT 60)
add_test(NAME scenario_long_lived_lite
         COMMAND /usr/bin/python3 ${RC3D_SERVER_RUNS} ${CMAKE_BINARY_DIR} long_lived_lite)
set_tests_properties(scenario_long_lived_lite PROPERTIES LABELS scenario TIMEOUT 300)
foreach(case real_forward_turn real_long_lived)
  add_test(NAME scenario_${case}
           COMMAND /usr/bin/python3 ${RC3D_SERVER_RUNS} ${CMAKE_BINARY_DIR} ${case})
  set_tests_properties(scenario_${case} PROPERTIES LABELS real-server TIMEOUT 600
                       SKIP_RETURN_CODE 77)
endforeach()
