# rc3d_agent: world model (orientation filter, fall detector), behaviour,
# motion (walk engine or stand PD), Boost.Asio client and the agent loop.
# rc3d-agent: the thin executable.
add_library(rc3d_agent
  src/orientation_filter.cpp
  src/fall_detector.cpp
  src/world_model.cpp
  src/behaviour.cpp
  src/stand_motion.cpp
  src/make_motion.cpp
  src/think_time.cpp
  src/tcp_client.cpp
  src/agent.cpp)
target_include_directories(rc3d_agent PUBLIC include)
target_link_libraries(rc3d_agent
  PUBLIC rc3d_parser rc3d_scenario rc3d_nao_joints Eigen3::Eigen
  PRIVATE Boost::boost Threads::Threads rc3d_flags)
# The walk engine joins as soon as walk/ defines rc3d_walk with the WalkEngine;
# until then the agent holds a stand with a joint PD (StandMotion).
if(TARGET rc3d_walk AND TARGET rc3d_walk_params AND
   EXISTS ${PROJECT_SOURCE_DIR}/walk/src/walk_engine.cpp)
  target_sources(rc3d_agent PRIVATE src/walk_motion.cpp)
  target_link_libraries(rc3d_agent PUBLIC rc3d_walk PRIVATE rc3d_walk_params)
  target_compile_definitions(rc3d_agent PRIVATE RC3D_HAVE_WALK=1)
  set(RC3D_AGENT_HAS_WALK ON PARENT_SCOPE)
else()
  message(STATUS "rc3d-agent: no walk engine yet (walk/ has no rc3d_walk WalkEngine); "
                 "the agent will only stand")
endif()

add_executable(rc3d-agent src/main.cpp)
target_link_libraries(rc3d-agent PRIVATE rc3d_agent rc3d_flags)

# rc3d-agent-bench: Google Benchmark of one agent cycle without sockets.
add_executable(rc3d-agent-bench bench/agent_bench.cpp)
target_link_libraries(rc3d-agent-bench PRIVATE rc3d_agent benchmark::benchmark rc3d_flags)
target_compile_definitions(rc3d-agent-bench PRIVATE
  RC3D_SHARED_DATA_DIR="${RC3D_SHARED_DATA_DIR}")
