# rc3d_sim_server: the networking and game layer of simserver-lite: agent and
# monitor ports (Boost.Asio, one thread), sessions and the connection sequence, the
# cycle of protocol.md §2.2 in real-time and sync mode, the referee rules we need,
# trainer commands and the rc3dGT ground-truth stream. The transport-free part
# (Simulation) is what rc3d-episode runs in process.
add_library(rc3d_sim_server
  src/options.cpp
  src/game_state.cpp
  src/monitor.cpp
  src/game_log.cpp
  src/trainer.cpp
  src/simulation.cpp
  src/simulation_trainer.cpp
  src/server.cpp
  src/connections.cpp
  src/agent_sessions.cpp
  src/monitor_sessions.cpp
  src/server_log.cpp
  src/sync_schedule.cpp
  src/cycle.cpp)
target_include_directories(rc3d_sim_server PUBLIC include)
target_link_libraries(rc3d_sim_server
  PUBLIC rc3d_sim_world rc3d_parser rc3d_nao Eigen3::Eigen Boost::system Threads::Threads
  PRIVATE rc3d_flags)
