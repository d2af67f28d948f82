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
          test_solvers_precondition.cpp
          test_solvers_optimality.cpp
  LIBS pemo::solvers pemo_ipopt_clock Threads::Threads)

# The KKT LDLᵀ is internal to the solvers module; its tests link the module's object library of
# it: on its own, and in Ipopt's MA27 slot, driven through libipopt's MA27 routines as Ipopt
# drives them.
pemo_add_gtest(test_solvers_ldl
  SOURCES test_solvers_ldl_order.cpp
          test_solvers_ldl_factor.cpp
          test_solvers_ldl_storage.cpp
          ldl_test_support.cpp
  LIBS pemo_solvers_ldl Eigen3::Eigen)
# Likewise the certificate's sign-constrained least squares, against the plain algorithm.
pemo_add_gtest(test_solvers_nnls SOURCES test_solvers_nnls.cpp nnls_reference.cpp
               LIBS pemo_solvers_nnls Eigen3::Eigen)
pemo_add_gtest(test_solvers_ma27_slot SOURCES test_solvers_ma27_slot.cpp
               LIBS pemo_solvers_ldl Eigen3::Eigen)

# A fake libhsl.so (fake_hsl.cpp) on the library path, to show that pemo's LDLᵀ keeps Ipopt's MA27
# slot after Ipopt's loader has loaded HSL.
add_library(pemo_fake_hsl SHARED fake_hsl.cpp)
set_target_properties(pemo_fake_hsl PROPERTIES OUTPUT_NAME hsl
                      LIBRARY_OUTPUT_DIRECTORY ${PROJECT_BINARY_DIR}/tests/fake_hsl)
pemo_add_gtest(test_solvers_hsl_slot
  SOURCES test_solvers_hsl_slot.cpp solvers_test_problems.cpp
  LIBS pemo::solvers ${CMAKE_DL_LIBS}
  ENVIRONMENT LD_LIBRARY_PATH=${PROJECT_BINARY_DIR}/tests/fake_hsl)
add_dependencies(test_solvers_hsl_slot pemo_fake_hsl)
