# The match harness: its game record on literal monitor messages and the tournament's
# statistics (unit); ./run match
# against simserver-lite with scripted stand-in teams: a short two-half match (score,
# goals, play modes, falls), a server that dies mid-match, a match stopped by SIGTERM
# (scenario); ./run tournament on a real two-worker Dask cluster (optimize).
rc3d_add_python_test(match_game_record SCRIPT game_test.py ARGS ${PROJECT_SOURCE_DIR}
                     LABELS unit TIMEOUT 60)
rc3d_add_python_test(match_tournament_statistics SCRIPT tournament_test.py
                     LABELS unit TIMEOUT 60)
rc3d_add_python_test(match_short_halves SCRIPT match_test.py ARGS ${CMAKE_BINARY_DIR} match
                     LABELS scenario TIMEOUT 300)
rc3d_add_python_test(match_server_dies SCRIPT match_test.py ARGS ${CMAKE_BINARY_DIR} server-dies
                     LABELS scenario TIMEOUT 300)
rc3d_add_python_test(match_interrupted SCRIPT match_test.py ARGS ${CMAKE_BINARY_DIR} interrupted
                     LABELS scenario TIMEOUT 300)
rc3d_add_python_test(match_tournament SCRIPT match_test.py ARGS ${CMAKE_BINARY_DIR} tournament
                     LABELS optimize TIMEOUT 600)
