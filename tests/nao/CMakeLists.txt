rc3d_add_gtest(nao_model_test SOURCES model_test.cpp LIBS rc3d_nao LABELS unit)
rc3d_add_gtest(nao_kinematics_test SOURCES kinematics_test.cpp LIBS rc3d_nao LABELS unit)
