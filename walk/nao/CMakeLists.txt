# The NAO of rcssserver3d as data, shared by the agent's kinematics and by the
# server's physics. Two targets:
#   rc3d_nao_joints - joint ids and wire names, header only, standard library only
#                     (the parser links this and nothing else)
#   rc3d_nao        - bodies, joints, robot types with geometry, and kinematics:
#                     whole-body FK and CoM, leg FK and analytic leg IK (Eigen)
add_library(rc3d_nao_joints INTERFACE)
target_include_directories(rc3d_nao_joints INTERFACE include)

add_library(rc3d_nao src/model.cpp src/kinematics.cpp)
target_include_directories(rc3d_nao PUBLIC include)
target_link_libraries(rc3d_nao PUBLIC rc3d_nao_joints Eigen3::Eigen PRIVATE rc3d_flags)
