# ctest script: rc3d-parse must fail on a bad log and name file, line and byte offset.
#   cmake -DTOOL=<rc3d-parse> -DWORK_DIR=<dir> -P rc3d_parse_bad_file.cmake
if(NOT TOOL OR NOT WORK_DIR)
  message(FATAL_ERROR "TOOL and WORK_DIR are required")
endif()
file(MAKE_DIRECTORY "${WORK_DIR}")
set(bad "${WORK_DIR}/rc3d_parse_bad.txt")
# Line 1 is fine, line 2 has nan in the gyro (byte 19), line 3 is unbalanced.
file(WRITE "${bad}"
  "(time (now 1.00))(GYR (n torso) (rt 0.00 0.00 0.00))\n"
  "(GYR (n torso) (rt nan 0.00 0.00))\n"
  "(time (now 1.00)\n")
execute_process(COMMAND "${TOOL}" "${bad}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(rc EQUAL 0)
  message(FATAL_ERROR "rc3d-parse accepted a bad file:\n${out}${err}")
endif()
foreach(expected "rc3d_parse_bad.txt:2: byte 19:" "rc3d_parse_bad.txt:3: byte 16:")
  string(FIND "${err}" "${expected}" at)
  if(at EQUAL -1)
    message(FATAL_ERROR "missing '${expected}' in the error output:\n${err}")
  endif()
endforeach()
string(FIND "${out}" "messages: 3" at)
if(at EQUAL -1)
  message(FATAL_ERROR "summary does not count 3 messages:\n${out}")
endif()
# --json carries the same errors.
execute_process(COMMAND "${TOOL}" --json "${bad}" RESULT_VARIABLE rc OUTPUT_VARIABLE out ERROR_QUIET)
string(FIND "${out}" "\"line\": 2, \"offset\": 19" at)
if(rc EQUAL 0 OR at EQUAL -1)
  message(FATAL_ERROR "--json: exit ${rc}, output:\n${out}")
endif()
# A missing file is an I/O error (exit 2), no options is a usage error (exit 2).
execute_process(COMMAND "${TOOL}" "${WORK_DIR}/no_such_file.txt" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "missing file: exit ${rc}, expected 2")
endif()
execute_process(COMMAND "${TOOL}" RESULT_VARIABLE rc OUTPUT_QUIET ERROR_QUIET)
if(NOT rc EQUAL 2)
  message(FATAL_ERROR "no arguments: exit ${rc}, expected 2")
endif()
