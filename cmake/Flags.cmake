# One INTERFACE target carries the project's warning and sanitizer flags; every
# target of the project links it privately.
add_library(rc3d_flags INTERFACE)
target_compile_options(rc3d_flags INTERFACE -Wall -Wextra -Wpedantic)
if(RC3D_WERROR)
  target_compile_options(rc3d_flags INTERFACE -Werror)
endif()
if(RC3D_SANITIZE)
  target_compile_options(rc3d_flags INTERFACE
    -fsanitize=address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer)
  target_link_options(rc3d_flags INTERFACE -fsanitize=address,undefined)
endif()

# Tests are labelled so that ./run test --sanitize can pick subsets:
#   unit      - pure maths and parsing, fast
#   protocol  - wire format and real sockets
#   sim       - needs the ODE world (simserver-lite)
#   scenario  - agent + simserver-lite end to end
function(rc3d_add_gtest name)
  cmake_parse_arguments(ARG "" "" "SOURCES;LIBS;LABELS" ${ARGN})
  add_executable(${name} ${ARG_SOURCES})
  target_link_libraries(${name} PRIVATE ${ARG_LIBS} GTest::gtest_main GTest::gmock rc3d_flags)
  target_compile_definitions(${name} PRIVATE
    RC3D_SHARED_DATA_DIR="${RC3D_SHARED_DATA_DIR}"
    RC3D_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
  add_test(NAME ${name} COMMAND ${name})
  set_tests_properties(${name} PROPERTIES LABELS "${ARG_LABELS}" TIMEOUT 600)
endfunction()

# Messages captured from the real rcssserver3d, kept in the repository
# (tests/data/rcssserver3d/README.md says how they were recorded).
set(RC3D_SHARED_DATA_DIR "${PROJECT_SOURCE_DIR}/tests/data/rcssserver3d"
    CACHE PATH "Folder of messages captured from the real rcssserver3d")
