# simserver-lite: targets are added by its issue.
add_subdirectory(world)
add_subdirectory(server)
# The executable: a thin main() over rc3d_sim_server.
add_executable(simserver-lite src/main.cpp)
target_link_libraries(simserver-lite PRIVATE rc3d_sim_server rc3d_flags)
