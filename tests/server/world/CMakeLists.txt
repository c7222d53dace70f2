# Tests of rc3d_sim_world (simserver-lite's physics world), label sim.
rc3d_add_gtest(sim_world_fidelity_test
  SOURCES fidelity_test.cpp replay.cpp
  LIBS rc3d_sim_world rc3d_parser
  LABELS sim)
rc3d_add_gtest(sim_world_test
  SOURCES world_test.cpp
  LIBS rc3d_sim_world rc3d_parser
  LABELS sim)
rc3d_add_gtest(sim_world_contact_test
  SOURCES contact_test.cpp
  LIBS rc3d_sim_world
  LABELS unit)
rc3d_add_gtest(sim_rsg_numbers_test
  SOURCES rsg_numbers_test.cpp
  LIBS rc3d_sim_world
  LABELS unit)
