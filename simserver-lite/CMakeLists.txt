# simserver-lite: targets are added by its issue.
add_subdirectory(world)
