#pragma once

// Everything of the spline module in one include.
#include "pemo/spline/boundary_map.hpp"
#include "pemo/spline/bspline_basis.hpp"
#include "pemo/spline/hodograph.hpp"
#include "pemo/spline/initial_guess.hpp"
#include "pemo/spline/joint_trajectory.hpp"
#include "pemo/spline/sampled_basis.hpp"
