# Tests of rc3d_sim_world: added below.
