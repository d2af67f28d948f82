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
