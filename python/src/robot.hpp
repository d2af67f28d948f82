#pragma once

/// @file robot.hpp
/// The object behind pemo.Model, shared by the files that hand out models.

#include <memory>
#include <vector>

#include "bindings.hpp"
#include "pemo/multibody/data.hpp"

namespace pemo::python {

/// The shared immutable model plus a workspace for single-state calls, which run with the GIL
/// held and so never share it between threads (batches make their own).
struct Robot {
  ModelPtr model;
  std::unique_ptr<multibody::Data> data;
  std::vector<int> allJoints;  ///< 0..N-1: every joint's wrench derivatives are computed

  explicit Robot(multibody::Model m);
  int nq() const { return model->nq(); }
};

}  // namespace pemo::python
