#pragma once
// Entry checks shared by the algorithms: a wrong size is a caller bug that must surface as a
// clear InputError, never as an out-of-bounds write into Data.

#include <Eigen/Core>

#include <string>

#include "pemo/multibody/data.hpp"
#include "pemo/multibody/model.hpp"

namespace pemo::multibody::detail {

void checkData(const Model& model, const Data& data, const char* function);
void checkVector(const Model& model, const Eigen::Ref<const Eigen::VectorXd>& x, const char* name,
                 const char* function);

}  // namespace pemo::multibody::detail
