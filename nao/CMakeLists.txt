# The robot and field kernel: the NAO of rcssserver3d and its world as data,
# shared by the parser, the agent's kinematics, the walk, the scenarios and the
# server's physics (docs/nao-model.md is its source). Two targets:
#   rc3d_nao_core - header only, standard library only (the parser and the
#                   scenario files link this and nothing else): joint ids and
#                   wire names (joints.hpp), the field, ball and vision constants
#                   (world.hpp), the walk command (walk_command.hpp)
#   rc3d_nao      - bodies, joints, robot types with geometry (model.hpp), the
#                   frames (frames.hpp) and kinematics: whole-body FK and CoM,
#                   leg FK and analytic leg IK (kinematics.hpp); Eigen
add_library(rc3d_nao_core INTERFACE)
target_include_directories(rc3d_nao_core INTERFACE include)

add_library(rc3d_nao src/model.cpp src/kinematics.cpp)
target_include_directories(rc3d_nao PUBLIC include)
target_link_libraries(rc3d_nao PUBLIC rc3d_nao_core Eigen3::Eigen PRIVATE rc3d_flags)
