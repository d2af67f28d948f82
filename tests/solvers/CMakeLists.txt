pemo_add_gtest(test_solvers
  SOURCES solvers_test_problems.cpp
          test_solvers_shared.cpp
  LIBS pemo::solvers Threads::Threads)
