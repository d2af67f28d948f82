# pemo's LDLᵀ and its MA27 slot for Ipopt are internal to the module but tested on their own
# (tests/solvers, tests/bench): they are compiled once, into an object library that the module
# and those tests share.
file(GLOB pemo_ldl_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/ldl/*.cpp)
add_library(pemo_solvers_ldl OBJECT ${pemo_ldl_sources} src/ipopt/ldl_slot.cpp)
target_include_directories(pemo_solvers_ldl PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_solvers_ldl PUBLIC PkgConfig::IPOPT SuiteSparse::AMD)
pemo_set_warnings(pemo_solvers_ldl)
# Likewise the certificate's sign-constrained least squares and its column-updated QR.
file(GLOB pemo_nnls_sources CONFIGURE_DEPENDS ${CMAKE_CURRENT_SOURCE_DIR}/src/nnls/*.cpp)
add_library(pemo_solvers_nnls OBJECT ${pemo_nnls_sources})
target_include_directories(pemo_solvers_nnls PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_solvers_nnls PUBLIC Eigen3::Eigen)
pemo_set_warnings(pemo_solvers_nnls)

# Backends live in src/nlopt/ and src/ipopt/; pemo_add_module globs src/ recursively.
pemo_add_module(solvers
  DEPS pemo::core Eigen3::Eigen
  PRIVATE_DEPS NLopt::nlopt_cxx PkgConfig::IPOPT SuiteSparse::AMD ${CMAKE_DL_LIBS}
  SOURCES $<TARGET_OBJECTS:pemo_solvers_ldl> $<TARGET_OBJECTS:pemo_solvers_nnls>
  EXCLUDE "/src/(ldl/|nnls/|ipopt/ldl_slot\\.cpp)")

# The opt-in replacement of Ipopt's clocks (ipopt_clock/cheap_ipopt_clock.cpp): an object
# library, so a program that links it gets the definitions in its own executable, where
# libipopt's calls bind to them. The pemo executable links it; libpemo_solvers does not.
add_library(pemo_ipopt_clock OBJECT ipopt_clock/cheap_ipopt_clock.cpp)
target_include_directories(pemo_ipopt_clock PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src)
target_link_libraries(pemo_ipopt_clock PUBLIC pemo::solvers PkgConfig::IPOPT ${CMAKE_DL_LIBS})
pemo_set_warnings(pemo_ipopt_clock)
