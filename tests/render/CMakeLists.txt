# ./run render (python/rc3d/render) and simserver-lite --record.
# The renderer on the kept game logs of tests/data/game-logs (stock and simserver-lite).
rc3d_add_python_test(render_test SCRIPT render_test.py LABELS unit TIMEOUT 400)
# --record end to end: two agents, the scripted trainer session, the live port rendered.
rc3d_add_python_test(render_record_test SCRIPT record_test.py ARGS ${CMAKE_BINARY_DIR}
                     LABELS scenario TIMEOUT 480)
