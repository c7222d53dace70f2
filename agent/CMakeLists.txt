# rc3d_agent: world model (orientation filter, fall detector), behaviour,
# motion (the walk engine), the agent's cycle without a transport
# (agent_cycle.hpp, with its options.hpp and run_summary.hpp) and the
# Boost.Asio runner around it (agent.hpp).
# rc3d-agent: the thin executable.
# The tuned walk parameters are compiled into the agent (make_motion.cpp).
set(RC3D_TUNED_WALK_FILE ${PROJECT_SOURCE_DIR}/walk/config/simserver-lite.yaml)
file(READ ${RC3D_TUNED_WALK_FILE} RC3D_TUNED_WALK_YAML)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${RC3D_TUNED_WALK_FILE})
configure_file(src/tuned_walk_params.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/tuned_walk_params.cpp
               @ONLY)
# The per-motion sets (walk/config/type<N>/<motion>.yaml, written by ./run optimize)
# are compiled in as well.
set(RC3D_WALK_SET_ENTRIES "")
foreach(type 0 1 2 3 4)
  foreach(motion forward backward side turn base)
    set(file ${PROJECT_SOURCE_DIR}/walk/config/type${type}/${motion}.yaml)
    if(EXISTS ${file})
      file(READ ${file} text)
      string(APPEND RC3D_WALK_SET_ENTRIES
             "    {${type}, \"${motion}\", \"walk/config/type${type}/${motion}.yaml\", R\"rc3d_yaml(${text})rc3d_yaml\"},\n")
      set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${file})
    endif()
  endforeach()
endforeach()
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/walk/config)
configure_file(src/builtin_walk_sets.cpp.in ${CMAKE_CURRENT_BINARY_DIR}/builtin_walk_sets.cpp @ONLY)

add_library(rc3d_agent
  src/orientation_filter.cpp
  src/fall_detector.cpp
  src/world_model.cpp
  src/scenario_behaviour.cpp
  src/camera.cpp
  src/localizer.cpp
  src/head_scan.cpp
  src/make_motion.cpp
  src/walk_motion.cpp
  src/keyframe_motion.cpp
  src/get_up_keyframes.cpp
  src/kick_poses.cpp
  src/param_text.cpp
  src/kick_keyframes.cpp
  src/lift_kick.cpp
  src/motion_selector.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/tuned_walk_params.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/builtin_walk_sets.cpp
  src/think_time.cpp
  src/tcp_client.cpp
  src/options.cpp
  src/cycle_log.cpp
  src/run_summary.cpp
  src/agent_cycle.cpp
  src/agent.cpp)
target_include_directories(rc3d_agent PUBLIC include)
target_link_libraries(rc3d_agent
  PUBLIC rc3d_parser rc3d_scenario rc3d_nao_core rc3d_walk Eigen3::Eigen
  PRIVATE rc3d_walk_params Boost::boost Threads::Threads rc3d_flags)

# The soccer player's library (agent/soccer/), which rc3d-agent --soccer runs.
add_subdirectory(soccer)

add_executable(rc3d-agent src/main.cpp)
target_link_libraries(rc3d-agent PRIVATE rc3d_agent rc3d_soccer rc3d_flags)

# rc3d-agent-bench: Google Benchmark of one agent cycle without sockets.
add_executable(rc3d-agent-bench bench/agent_bench.cpp)
target_link_libraries(rc3d-agent-bench PRIVATE rc3d_agent benchmark::benchmark rc3d_flags)
target_compile_definitions(rc3d-agent-bench PRIVATE
  RC3D_SHARED_DATA_DIR="${RC3D_SHARED_DATA_DIR}")
