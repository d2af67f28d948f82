# Backends live in src/nlopt/ and src/ipopt/; pemo_add_module globs src/ recursively.
pemo_add_module(solvers
  DEPS pemo::core Eigen3::Eigen
  PRIVATE_DEPS NLopt::nlopt_cxx PkgConfig::IPOPT ${CMAKE_DL_LIBS})
