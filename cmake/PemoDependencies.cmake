# Every external dependency is found here, once, so modules only name targets.
# The Debian package list that provides them lives in scripts/debian-packages.txt.
find_package(Eigen3 3.3 REQUIRED NO_MODULE)
find_package(PkgConfig REQUIRED)
find_package(urdfdom REQUIRED)
# The URDF loader also calls urdfdom's own dependencies directly: TinyXML (Debian ships only a
# pkg-config file for it) and console_bridge (urdfdom's error messages).
pkg_check_modules(TINYXML REQUIRED IMPORTED_TARGET GLOBAL tinyxml)
find_package(console_bridge REQUIRED)
pkg_check_modules(IPOPT REQUIRED IMPORTED_TARGET GLOBAL ipopt)
# Debian installs two NLoptConfig.cmake (C and C++) that shadow each other; pkg-config is exact.
pkg_check_modules(NLOPT_CXX REQUIRED IMPORTED_TARGET GLOBAL nlopt_cxx)
add_library(NLopt::nlopt_cxx ALIAS PkgConfig::NLOPT_CXX)
# SuiteSparse's AMD orders pemo's LDLᵀ; Debian's SuiteSparse 5 has neither a CMake package nor a
# pkg-config file for it.
find_path(AMD_INCLUDE_DIR suitesparse/amd.h REQUIRED)
find_library(AMD_LIBRARY amd REQUIRED)
add_library(SuiteSparse::AMD UNKNOWN IMPORTED GLOBAL)
set_target_properties(SuiteSparse::AMD PROPERTIES IMPORTED_LOCATION ${AMD_LIBRARY}
                      INTERFACE_INCLUDE_DIRECTORIES ${AMD_INCLUDE_DIR})
find_package(yaml-cpp REQUIRED)
find_package(nlohmann_json 3.2 REQUIRED)
find_package(CLI11 REQUIRED)
find_package(Threads REQUIRED)

if(PEMO_BUILD_TESTS)
  find_package(GTest REQUIRED)
  find_package(benchmark QUIET)
  # The independent reference of the dynamics tests: without it they would silently not exist.
  find_package(orocos_kdl REQUIRED)
endif()
