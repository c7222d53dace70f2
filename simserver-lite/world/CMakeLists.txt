# rc3d_sim_world: the ODE physics world of simserver-lite and the perceptor
# values it produces (nao-model.md §2-§8, protocol.md §5).
# One file per concern; src/*.hpp are private (README.md, "Files").
add_library(rc3d_sim_world
  src/world.cpp
  src/robot_builder.cpp
  src/contacts.cpp
  src/sensors.cpp
  src/vision.cpp
  src/vision_exact.cpp
  src/placement.cpp
  src/joint_motors.cpp
  src/ground_truth.cpp
  src/self_collision.cpp
  src/float_emulation.cpp
  src/rsg_numbers.cpp)
target_include_directories(rc3d_sim_world PUBLIC include)
target_link_libraries(rc3d_sim_world
  PUBLIC rc3d_nao rc3d_parser Eigen3::Eigen
  PRIVATE PkgConfig::ODE rc3d_flags)

# Benchmark (not a test): simulated seconds per wall second, 1 / 11 / 22 NAOs.
add_executable(rc3d-sim-bench bench/world_bench.cpp)
target_link_libraries(rc3d-sim-bench PRIVATE rc3d_sim_world benchmark::benchmark rc3d_flags)
