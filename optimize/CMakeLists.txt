# optimize/: the walk optimizer. rc3d_episode runs one headless walk
# episode (simserver-lite's Simulation and the agent's AgentCycle in one process);
# rc3d-episode is its command line, which the Python optimizer (optimizer/) runs
# on Dask workers.
add_library(rc3d_episode src/episode.cpp)
target_include_directories(rc3d_episode PUBLIC include)
target_link_libraries(rc3d_episode PUBLIC rc3d_agent rc3d_sim_server PRIVATE rc3d_flags)

add_executable(rc3d-episode tools/episode_main.cpp)
target_link_libraries(rc3d-episode PRIVATE rc3d_episode rc3d_flags)
