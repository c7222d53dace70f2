# One folder of GoogleTest suites per library; see rc3d_add_gtest in cmake/Flags.cmake.
add_subdirectory(nao)
add_subdirectory(parser)
add_subdirectory(walk)
add_subdirectory(server)
add_subdirectory(agent)
add_subdirectory(scenarios)
add_subdirectory(optimize)
add_subdirectory(experiments)
