# One executable for the module: the backends share the test-problem table.
pemo_add_gtest(test_solvers
  SOURCES solvers_test_problems.cpp
          test_solvers_shared.cpp
          test_solvers_backend_behaviour.cpp
          test_solvers_evaluator.cpp
          test_solvers_registry.cpp
          test_solvers_evaluation_faults.cpp
          test_solvers_sr1.cpp
          test_solvers_multipliers.cpp
          test_solvers_ipopt_defaults.cpp
          test_solvers_row_screen.cpp
  LIBS pemo::solvers Threads::Threads)

# pemo's LDLᵀ in Ipopt's MA27 slot, driven through libipopt's MA27 routines as Ipopt drives them.
file(GLOB pemo_ldl_slot_sources CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/solvers/src/ldl/*.cpp)
pemo_add_gtest(test_solvers_ma27_slot
  SOURCES test_solvers_ma27_slot.cpp ${PROJECT_SOURCE_DIR}/solvers/src/ipopt/ldl_slot.cpp
          ${pemo_ldl_slot_sources}
  LIBS Eigen3::Eigen PkgConfig::IPOPT)
target_include_directories(test_solvers_ma27_slot PRIVATE ${PROJECT_SOURCE_DIR}/solvers/src)
