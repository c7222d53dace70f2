# Every dependency comes from a Debian package. A missing one stops configure
# with the exact package to install (./run installs them for you).

function(rc3d_missing what package)
  message(FATAL_ERROR
    "${what} not found. Install it with:\n"
    "    sudo apt-get install ${package}\n"
    "(or run ./run test, which installs the project's Debian packages)")
endfunction()

find_package(Eigen3 3.3 QUIET NO_MODULE)
if(NOT TARGET Eigen3::Eigen)
  rc3d_missing("Eigen 3" libeigen3-dev)
endif()

find_package(Boost 1.74 QUIET COMPONENTS system)
if(NOT Boost_FOUND)
  rc3d_missing("Boost (Asio, system)" "libboost-dev libboost-system-dev")
endif()

find_package(PkgConfig QUIET)
if(NOT PKG_CONFIG_FOUND)
  rc3d_missing("pkg-config" pkg-config)
endif()
pkg_check_modules(ODE QUIET IMPORTED_TARGET ode)
if(NOT ODE_FOUND)
  rc3d_missing("ODE (Open Dynamics Engine)" libode-dev)
endif()

find_package(GTest QUIET)
if(NOT TARGET GTest::gtest_main)
  rc3d_missing("GoogleTest" "libgtest-dev libgmock-dev")
endif()

find_package(benchmark QUIET)
if(NOT TARGET benchmark::benchmark)
  rc3d_missing("Google Benchmark" libbenchmark-dev)
endif()

find_package(yaml-cpp QUIET)
if(NOT TARGET yaml-cpp)
  rc3d_missing("yaml-cpp" libyaml-cpp-dev)
endif()

find_package(Threads REQUIRED)
