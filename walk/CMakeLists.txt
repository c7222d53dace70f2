# rc3d_walk: the paper's walk engine as a pipeline of value stages (Eigen and
# the NAO model only; never Boost, ODE or the parser).
add_library(rc3d_walk
  src/geometry.cpp
  src/foot_planner.cpp
  src/zmp_reference.cpp
  src/preview_controller.cpp
  src/swing_foot.cpp
  src/active_balance.cpp
  src/pose_solver.cpp
  src/joint_controller.cpp
  src/walk_engine.cpp
  src/motion_sets.cpp)
target_include_directories(rc3d_walk PUBLIC include)
target_link_libraries(rc3d_walk PUBLIC rc3d_nao Eigen3::Eigen PRIVATE rc3d_flags)

# rc3d_walk_params: walk parameter files (YAML). Separate so that rc3d_walk
# itself stays Eigen-only.
add_library(rc3d_walk_params params/src/params_file.cpp)
target_include_directories(rc3d_walk_params PUBLIC params/include)
target_link_libraries(rc3d_walk_params PUBLIC rc3d_walk PRIVATE yaml-cpp rc3d_flags)

# rc3d-walk-csv: the engine alone through a command timeline -> CSV of the
# paper's Figs. 5, 7, 8, 9 (footsteps, ZMP reference and model ZMP, CoM, feet, G_p).
add_executable(rc3d-walk-csv tools/walk_csv.cpp)
target_link_libraries(rc3d-walk-csv PRIVATE rc3d_walk_params rc3d_flags)

# rc3d-walk-bench: Google Benchmark of WalkEngine::update and the preview gains.
add_executable(rc3d-walk-bench bench/walk_bench.cpp)
target_link_libraries(rc3d-walk-bench PRIVATE rc3d_walk benchmark::benchmark rc3d_flags)
