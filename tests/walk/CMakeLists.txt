# Walk engine tests: no simulator, every stage alone and the whole engine.
rc3d_add_gtest(walk_preview_test SOURCES preview_test.cpp LIBS rc3d_walk LABELS unit)
rc3d_add_gtest(walk_planner_test SOURCES planner_test.cpp LIBS rc3d_walk LABELS unit)
rc3d_add_gtest(walk_stages_test SOURCES stages_test.cpp LIBS rc3d_walk LABELS unit)
rc3d_add_gtest(walk_engine_test SOURCES engine_test.cpp LIBS rc3d_walk LABELS unit)
rc3d_add_gtest(walk_params_test SOURCES params_test.cpp LIBS rc3d_walk_params LABELS unit)
rc3d_add_gtest(walk_motion_sets_test SOURCES motion_sets_test.cpp LIBS rc3d_walk LABELS unit)
