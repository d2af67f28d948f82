# Every external dependency is found here, once, so modules only name targets.
# The Debian package list that provides them lives in scripts/debian-packages.txt.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(urdfdom REQUIRED)
find_package(PkgConfig REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
# Debian installs two NLoptConfig.cmake (C and C++) that shadow each other; pkg-config is exact.
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET GLOBAL nlopt_cxx)
add_library(NLopt::nlopt_cxx ALIAS PkgConfig::NLOPT_CXX)
find_package(Boost 1.71 REQUIRED COMPONENTS filesystem)
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)


if(PEMO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark QUIET)
  find_package(orocos_kdl QUIET)
endif()
