# Scenario files (files/*.yaml), the library that reads and validates them, and
# rc3d-scenario (check / print as JSON), which the Python runner and bench
# (python/rc3d/runner, python/rc3d/bench.py: ./run scenario, ./run bench) call.
add_library(rc3d_scenario src/scenario.cpp)
target_include_directories(rc3d_scenario PUBLIC include)
target_link_libraries(rc3d_scenario PUBLIC rc3d_nao_core PRIVATE yaml-cpp rc3d_flags)
target_compile_definitions(rc3d_scenario PRIVATE
  RC3D_SCENARIO_DIR="${CMAKE_CURRENT_SOURCE_DIR}/files")

add_executable(rc3d-scenario src/scenario_tool.cpp)
target_link_libraries(rc3d-scenario PRIVATE rc3d_scenario rc3d_flags)
