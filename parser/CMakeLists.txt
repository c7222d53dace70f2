# parser/: the SimSpark wire format in both directions. Standard library
# and the header-only joint table only: no Eigen, no Boost, no ODE.
add_library(rc3d_parser
  src/framing.cpp
  src/sexp.cpp
  src/numbers.cpp
  src/perception.cpp
  src/perception_sensors.cpp
  src/perception_see.cpp
  src/effectors.cpp
  src/server.cpp)
target_include_directories(rc3d_parser PUBLIC include)
target_link_libraries(rc3d_parser PUBLIC rc3d_nao_core PRIVATE rc3d_flags)

# rc3d-parse FILE...: summary and errors of a message log (one message per line).
add_executable(rc3d-parse tools/rc3d_parse_main.cpp)
target_link_libraries(rc3d-parse PRIVATE rc3d_parser rc3d_flags)

# rc3d-parser-bench: Google Benchmark over the captured messages (not a test).
add_executable(rc3d-parser-bench bench/parser_bench.cpp)
target_link_libraries(rc3d-parser-bench PRIVATE rc3d_parser benchmark::benchmark rc3d_flags)
target_compile_definitions(rc3d-parser-bench PRIVATE RC3D_SHARED_DATA_DIR="${RC3D_SHARED_DATA_DIR}")

# rc3d-parser-fuzz: the fuzz target of fuzz/parser_fuzz.cpp. With clang it is a
# libFuzzer binary; with gcc (no libFuzzer) fuzz/fuzz_driver.cpp mutates seed
# messages for a bounded time. Build it with -DRC3D_SANITIZE=ON to catch memory errors.
if(CMAKE_CXX_COMPILER_ID MATCHES "Clang")
  add_executable(rc3d-parser-fuzz fuzz/parser_fuzz.cpp)
  target_compile_options(rc3d-parser-fuzz PRIVATE -fsanitize=fuzzer)
  target_link_options(rc3d-parser-fuzz PRIVATE -fsanitize=fuzzer)
  set(RC3D_PARSER_FUZZ_LIBFUZZER ON PARENT_SCOPE)
else()
  add_executable(rc3d-parser-fuzz fuzz/parser_fuzz.cpp fuzz/fuzz_driver.cpp)
  set(RC3D_PARSER_FUZZ_LIBFUZZER OFF PARENT_SCOPE)
endif()
target_link_libraries(rc3d-parser-fuzz PRIVATE rc3d_parser rc3d_flags)
