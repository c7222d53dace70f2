cmake_minimum_required(VERSION 3.25)
project(rc3d_walk VERSION 0.1.0 LANGUAGES CXX)

# A RoboCup 3D Soccer Simulation agent built around the omnidirectional walk of
# Shafii et al., with simserver-lite, a bundled ODE stand-in for rcssserver3d.

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_EXPORT_COMPILE_COMMANDS ON)
if(NOT CMAKE_BUILD_TYPE)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "Build type" FORCE)
endif()

option(RC3D_WERROR "Treat compiler warnings as errors (CI turns this on)" OFF)
option(RC3D_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)

# ccache, when installed, makes rebuilds (and several checkouts side by side) cheap.
# Optional: nothing depends on it.
find_program(RC3D_CCACHE ccache)
if(RC3D_CCACHE AND NOT CMAKE_CXX_COMPILER_LAUNCHER)
  set(CMAKE_CXX_COMPILER_LAUNCHER ${RC3D_CCACHE})
endif()

include(cmake/Dependencies.cmake)
include(cmake/Flags.cmake)

enable_testing()

# The link graph is the layering: nao/ is the robot and field kernel that every
# other folder uses (its header-only part needs the standard library, the rest
# Eigen); parser/ needs the standard library only; walk/ needs Eigen only.
add_subdirectory(nao)
add_subdirectory(parser)
add_subdirectory(walk)
add_subdirectory(simserver-lite)
add_subdirectory(agent)
add_subdirectory(scenarios)
add_subdirectory(optimize)
add_subdirectory(tests)
