pemo_add_gtest(test_spline
  SOURCES test_spline_basis.cpp test_spline_golden.cpp test_spline_sampled.cpp
          test_spline_trajectory.cpp test_spline_boundary.cpp test_spline_hodograph.cpp
          test_spline_initial_guess.cpp
  LIBS pemo::spline)
