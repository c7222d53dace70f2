rc3d_add_gtest(nao_model_test SOURCES model_test.cpp LIBS rc3d_nao LABELS unit)
