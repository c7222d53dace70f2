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
# server), driven by integration_test.py (the tests and the runner need only the
# standard library).
foreach(case bad_scenario unreachable_server server_dies malformed_message scene_graph_capture)
  rc3d_add_python_test(scenario_${case} SCRIPT integration_test.py
                       ARGS ${CMAKE_BINARY_DIR} ${case} LABELS scenario TIMEOUT 120
                       ENVIRONMENT "RC3D_SHARED_DATA_DIR=${RC3D_SHARED_DATA_DIR}")
endforeach()
# The walking cases: agent + simserver-lite through real sockets.
foreach(case walk_forward stop_stands return_to_start scene_graph episode_matches_sockets)
  rc3d_add_python_test(scenario_${case} SCRIPT integration_test.py
                       ARGS ${CMAKE_BINARY_DIR} ${case} LABELS scenario TIMEOUT 300)
endforeach()

# The runner's measurements on synthetic tracks, its framing, seeds, agent-log
# columns and kick-off rule (Python unittest).
rc3d_add_python_test(scenario_runner_test SCRIPT runner_test.py LABELS unit TIMEOUT 60)

# Runs against a long-lived server (the runner's game reset), and against the
# stock rcssserver3d named by RC3D_RCSSSERVER3D (label real-server; exit 77 =
# skipped with a message when it is not set). server_runs_test.py --help.
rc3d_add_python_test(scenario_reset_unit SCRIPT server_runs_test.py
                     ARGS ${CMAKE_BINARY_DIR} reset_unit LABELS unit TIMEOUT 60)
rc3d_add_python_test(scenario_long_lived_lite SCRIPT server_runs_test.py
                     ARGS ${CMAKE_BINARY_DIR} long_lived_lite LABELS scenario TIMEOUT 300)
foreach(case real_forward_turn real_long_lived)
  rc3d_add_python_test(scenario_${case} SCRIPT server_runs_test.py
                       ARGS ${CMAKE_BINARY_DIR} ${case} LABELS real-server TIMEOUT 600
                       PROPERTIES SKIP_RETURN_CODE 77)
endforeach()

# Referee scenarios (scenarios/referee) on simserver-lite, each trace compared with the
# stock server's recording (tests/data/referee-0.7.3; with the per-half counts of the
# monitor stream where the stock one is stored); the parts that
# referee_expected_failures.txt lists must still differ. No stock server needed.
file(GLOB referee_scenarios CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/scenarios/referee/*.yaml)
foreach(file ${referee_scenarios})
  get_filename_component(name ${file} NAME_WE)
  rc3d_add_python_test(referee_${name} SCRIPT referee_scenarios_test.py
                       ARGS $<TARGET_FILE:simserver-lite> ${name} LABELS scenario TIMEOUT 300)
endforeach()
# The harness alone: scenario files, traces, monitor parsing, counts, the catalogue.
rc3d_add_python_test(referee_harness_unit SCRIPT referee_harness_test.py LABELS unit TIMEOUT 60)
# Kicks with either foot and a short pass, judged by the ball's ground truth (in process, ~4 s).
rc3d_add_gtest(kick_episode_test
  SOURCES kick_episode_test.cpp
  LIBS rc3d_episode
  LABELS scenario)
