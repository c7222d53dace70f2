# The experiments' pure pieces (Python unittest, standard library only).
add_test(NAME experiment_localisation_test
         COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/localisation_test.py)
set_tests_properties(experiment_localisation_test PROPERTIES LABELS unit TIMEOUT 60)
