# The experiments (./run experiment NAME): their pure pieces (unit, Python unittest,
# standard library only), and pushes that do and do not fell the robot, in process
# and over simserver-lite's sockets (scenario).
rc3d_add_python_test(experiment_localisation_test SCRIPT localisation_test.py
                     LABELS unit TIMEOUT 60)
rc3d_add_python_test(push_recovery_unit SCRIPT push_recovery_test.py ARGS unit
                     LABELS unit TIMEOUT 60)
foreach(case episode sockets)
  rc3d_add_python_test(push_recovery_${case} SCRIPT push_recovery_test.py
                       ARGS ${CMAKE_BINARY_DIR} ${case} LABELS scenario TIMEOUT 120)
endforeach()
rc3d_add_python_test(experiment_get_up_test SCRIPT get_up_test.py LABELS unit TIMEOUT 60)
# The kick experiment over a server's sockets: its pure pieces, and one long kick
# through simserver-lite's sockets as on the stock server (ball by the trainer).
rc3d_add_python_test(experiment_kick_unit SCRIPT kick_test.py ARGS unit LABELS unit TIMEOUT 60)
rc3d_add_python_test(experiment_kick_sockets SCRIPT kick_test.py ARGS ${CMAKE_BINARY_DIR} sockets
                     LABELS scenario TIMEOUT 180)
