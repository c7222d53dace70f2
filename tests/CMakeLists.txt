# One folder of GoogleTest suites per library; see rc3d_add_gtest in cmake/Flags.cmake.

# rc3d_add_python_test(NAME SCRIPT file.py [ARGS ...] LABELS ... TIMEOUT s
#                      [ENVIRONMENT VAR=value ...] [PROPERTIES ...])
# A Python test: Debian's /usr/bin/python3 runs a script of this folder with the
# package python/rc3d on its PYTHONPATH (and no bytecode written into the sources).
function(rc3d_add_python_test name)
  cmake_parse_arguments(T "" "SCRIPT;TIMEOUT" "ARGS;LABELS;ENVIRONMENT;PROPERTIES" ${ARGN})
  add_test(NAME ${name}
           COMMAND /usr/bin/python3 ${CMAKE_CURRENT_SOURCE_DIR}/${T_SCRIPT} ${T_ARGS})
  set(env "PYTHONPATH=${PROJECT_SOURCE_DIR}/python" "PYTHONDONTWRITEBYTECODE=1" ${T_ENVIRONMENT})
  set_tests_properties(${name} PROPERTIES LABELS "${T_LABELS}" TIMEOUT ${T_TIMEOUT}
                       ENVIRONMENT "${env}" ${T_PROPERTIES})
endfunction()

add_subdirectory(nao)
add_subdirectory(parser)
add_subdirectory(walk)
add_subdirectory(server)
add_subdirectory(agent)
add_subdirectory(scenarios)
add_subdirectory(optimize)
add_subdirectory(experiments)
add_subdirectory(render)
add_subdirectory(match)
