# simserver-lite: the world, the referee, the server layer, the executable and its
# benchmark.
add_subdirectory(world)
add_subdirectory(referee)
add_subdirectory(server)
# The executable: a thin main() over rc3d_sim_server.
add_executable(simserver-lite src/main.cpp)
target_link_libraries(simserver-lite PRIVATE rc3d_sim_server rc3d_flags)
# Benchmark (not a test): simulated seconds per wall second in sync mode.
add_executable(rc3d-server-bench bench/server_bench.cpp)
target_link_libraries(rc3d-server-bench PRIVATE rc3d_parser rc3d_nao_core Boost::system
  Threads::Threads rc3d_flags)
target_compile_definitions(rc3d-server-bench PRIVATE
  SIMSERVER_LITE_EXE="$<TARGET_FILE:simserver-lite>")
add_dependencies(rc3d-server-bench simserver-lite)
add_subdirectory(fidelity/ode_trace)
