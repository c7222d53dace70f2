# Scenario file format (unit) and agent + simserver-lite end to end (scenario).
rc3d_add_gtest(scenario_file_test
  SOURCES scenario_file_test.cpp
  LIBS rc3d_scenario
  LABELS unit)
