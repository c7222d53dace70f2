# Tests of server are added by its issue.
add_subdirectory(world)
