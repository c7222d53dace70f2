# Tests of parser/ (issue 2). Labels: protocol = wire format, unit = pure functions.
rc3d_add_gtest(parser_numbers_test SOURCES numbers_test.cpp LIBS rc3d_parser LABELS unit)
rc3d_add_gtest(parser_framing_test SOURCES framing_test.cpp LIBS rc3d_parser LABELS protocol)
rc3d_add_gtest(parser_sexp_test SOURCES sexp_test.cpp LIBS rc3d_parser LABELS protocol)
rc3d_add_gtest(parser_captures_test SOURCES captures_test.cpp LIBS rc3d_parser LABELS protocol)
rc3d_add_gtest(parser_bad_input_test SOURCES bad_input_test.cpp LIBS rc3d_parser LABELS protocol)
rc3d_add_gtest(parser_roundtrip_test SOURCES roundtrip_test.cpp LIBS rc3d_parser LABELS protocol)
rc3d_add_gtest(parser_effectors_test SOURCES effectors_test.cpp LIBS rc3d_parser LABELS protocol)
