# The experiments (./run experiment NAME): their pure pieces (unit, Python unittest,
# standard library only), and pushes that do and do not fell the robot, in process
# and over simserver-lite's sockets (scenario).
add_test(NAME experiment_localisation_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/localisation_test.py)
set_tests_properties(experiment_localisation_test PROPERTIES LABELS unit TIMEOUT 60)

set(RC3D_PUSH_TEST ${CMAKE_CURRENT_SOURCE_DIR}/push_recovery_test.py)
add_test(NAME push_recovery_unit COMMAND /usr/bin/python3 ${RC3D_PUSH_TEST} unit)
set_tests_properties(push_recovery_unit PROPERTIES LABELS unit TIMEOUT 60)
foreach(case episode sockets)
  add_test(NAME push_recovery_${case}
           COMMAND /usr/bin/python3 ${RC3D_PUSH_TEST} ${CMAKE_BINARY_DIR} ${case})
  set_tests_properties(push_recovery_${case} PROPERTIES LABELS scenario TIMEOUT 120)
endforeach()

add_test(NAME experiment_get_up_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/get_up_test.py)
set_tests_properties(experiment_get_up_test PROPERTIES LABELS unit TIMEOUT 60)
