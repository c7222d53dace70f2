# parser/: the SimSpark wire format in both directions (issue 2). Standard library
# and the header-only joint table only: no Eigen, no Boost, no ODE.
add_library(rc3d_parser
  src/framing.cpp
  src/sexp.cpp
  src/numbers.cpp
  src/perception.cpp
  src/effectors.cpp
  src/server.cpp)
target_include_directories(rc3d_parser PUBLIC include)
target_link_libraries(rc3d_parser PUBLIC rc3d_nao_joints PRIVATE rc3d_flags)
