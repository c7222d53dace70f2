# ./run experiment push-recovery: its pure pieces (unit), and pushes that do and do
# not fell the robot, in process and over simserver-lite's sockets (scenario).
set(RC3D_PUSH_TEST ${CMAKE_CURRENT_SOURCE_DIR}/push_recovery_test.py)
add_test(NAME push_recovery_unit COMMAND /usr/bin/python3 ${RC3D_PUSH_TEST} unit)
set_tests_properties(push_recovery_unit PROPERTIES LABELS unit TIMEOUT 60)
foreach(case episode sockets)
  add_test(NAME push_recovery_${case}
           COMMAND /usr/bin/python3 ${RC3D_PUSH_TEST} ${CMAKE_BINARY_DIR} ${case})
  set_tests_properties(push_recovery_${case} PROPERTIES LABELS scenario TIMEOUT 120)
endforeach()
